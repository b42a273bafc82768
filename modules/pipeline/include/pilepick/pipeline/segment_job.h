#pragma once
/// \file
/// \brief `pilepick segment` and `pilepick eval`: run a segmenter over images and score
/// predictions against ground truth.
#include <string>

#include "pilepick/evaluate/segmentation_eval.h"

namespace pilepick {

struct SegmentJob {
  std::string model;      ///< model file of the net backend
  std::string input;      ///< an RGB PNG, a scene YAML, a COCO-amodal JSON, or a dataset folder holding one
  std::string out;        ///< predictions.json and overlays/ go here
  std::string catalog;    ///< for scene inputs and class names
  /// The segmenter's own operating point, chosen on thesis-val (best F1 of segmentation
  /// accuracy and recall): all four mirror views, and the lower score that their average allows.
  float score_threshold = 0.2f;
  int views = 4;          ///< NetDecode::views
  bool overlays = true;
};

/// \brief Segments every image of the input; returns the number of images.
int runSegmentJob(const SegmentJob& job);

/// \brief Scores a COCO results file against a COCO-amodal file, comparing predicted masks
/// with the full masks (`annotation` "full") or the visible ones ("visible"). Throws
/// InputError when image ids or mask sizes do not match.
SegmentationReport evaluateFiles(const std::string& predictions, const std::string& ground_truth,
                                 const std::string& annotation, double min_score);

}  // namespace pilepick
