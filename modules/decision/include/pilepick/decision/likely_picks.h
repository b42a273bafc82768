#pragma once
/// \file
/// \brief With a learned blocking judge, the next object is chosen as the one most probably
/// right to take: free of blockers, and the target or blocking it. Thresholding each pair
/// first and reasoning on the surviving edges loses what the probabilities say: a target
/// blocked at 0.51 and a blocker free at 0.49 look alike. A judge may carry a pick ranker,
/// which then orders the candidates by P(taking it is right) from measurements of each
/// (pickFeatureNames): the pairs' product treats as independent what was seen in one overlap.
#include <string>
#include <vector>

#include "pilepick/core/occlusion_graph.h"
#include "pilepick/core/segments.h"
#include "pilepick/decision/blocking.h"

namespace pilepick {

/// \brief One segment as a candidate for the next pick.
struct LikelyPick {
  int segment = -1;
  double free = 1;    ///< P(nothing lies on it): the product of 1 - P(j blocks it) over the other segments
  double useful = 0;  ///< P(it is a target or blocks one): 1 for a target, else the most probable chain of blocking pairs to one
  int toward = -1;    ///< the target that chain ends at: the segment itself when it is a target
  double score = 0;   ///< the probability that taking it is right: free x useful, or the judge's pick ranker's
  double rank = 0;    ///< what the picks are ordered by: free x useful ^ BlockingParams::useful_exponent, or `score` with a pick ranker
  std::vector<double> features;  ///< in the order of pickFeatureNames(): what a pick ranker weighs
};

/// \brief The names of LikelyPick::features, in order.
const std::vector<std::string>& pickFeatureNames();

/// \brief The version of what the names of pickFeatureNames() mean, as kBlockingFeatureSchema
/// is for the pairs': a pick ranker trained under another is refused.
constexpr int kPickFeatureSchema = 1;

/// \brief The targets and every segment with a chain of candidate pairs into one of them, by
/// rank, highest first (ties: a target, then the lower index). The targets are every segment
/// of the wanted class: any of them is what the robot came for. Requires `params.model` and
/// at least one target; throws std::invalid_argument without them or on bad indices.
std::vector<LikelyPick> likelyPicks(const std::vector<int>& targets, const Segments& segments, const OcclusionGraph& graph,
                                    const BlockingParams& params);

}  // namespace pilepick
