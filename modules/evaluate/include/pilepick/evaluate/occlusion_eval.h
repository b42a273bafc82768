#pragma once
/// \file
/// \brief Scoring predicted occlusion graphs against the renderer's truth: edge precision
/// and recall, and top-of-pile accuracy (is an object named uncovered really uncovered).
#include <string>
#include <utility>
#include <vector>

#include "pilepick/core/occlusion_graph.h"

namespace pilepick {

/// \brief Counts over one or many images; the rates follow from them.
struct OcclusionTally {
  int images = 0;
  int predicted_edges = 0;      ///< edges of the predicted graphs
  int correct_edges = 0;        ///< of those, the truth holds them (either way when the truth is ambiguous)
  int true_edges = 0;           ///< edges of the true graphs
  int recalled_edges = 0;       ///< of those, predicted in the right direction
  int predicted_uncovered = 0;  ///< matched objects the prediction names uncovered
  int correct_uncovered = 0;    ///< of those, nothing truly covers them
  long overlap_pixels = 0;      ///< pixels of overlapping true full masks with depth (oracle runs)
  long owned_correctly = 0;     ///< of those, fusion's owner is the renderer's

  double precision() const { return predicted_edges ? static_cast<double>(correct_edges) / predicted_edges : 1.0; }
  double recall() const { return true_edges ? static_cast<double>(recalled_edges) / true_edges : 1.0; }
  double topAccuracy() const { return predicted_uncovered ? static_cast<double>(correct_uncovered) / predicted_uncovered : 1.0; }
  double ownership() const { return overlap_pixels ? static_cast<double>(owned_correctly) / overlap_pixels : 1.0; }
  OcclusionTally& operator+=(const OcclusionTally& o);
};

/// \brief Scores one image. `match[k]` is the true node of predicted node k, or -1 when it
/// matches no true object (its edges are then false). True nodes no prediction matches
/// keep their edges, which count as missed.
OcclusionTally scoreOcclusion(const OcclusionGraph& predicted, const OcclusionGraph& truth, const std::vector<int>& match);

/// \brief The tallies of several runs as a JSON list, each with its label as "run".
std::string occlusionJson(const std::vector<std::pair<std::string, OcclusionTally>>& runs);

/// \brief Markdown table rows for several runs side by side.
std::string occlusionMarkdown(const std::vector<std::pair<std::string, OcclusionTally>>& runs);

}  // namespace pilepick
