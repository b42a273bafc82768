#pragma once
/// \file
/// \brief Scoring predicted masks against ground truth: the thesis's Classifier
/// Accuracy Tool (segmentation accuracy, classification accuracy), recall, and COCO's
/// mask AP (101-point interpolation over IoU 0.50:0.95), overall, per class and by how
/// occluded the ground-truth object is.
#include <map>
#include <string>
#include <vector>

#include "pilepick/core/rle.h"

namespace pilepick {

/// \brief A ground-truth object to score against.
struct EvalTruth {
  long image_id = 0;
  int class_id = 0;
  Rle mask;                     ///< the mask predictions are compared with (full or visible)
  double visible_fraction = 1;  ///< visible / full area, for the occlusion bins
  bool ignore = false;          ///< neither a miss nor a false positive in AP
};

/// \brief A predicted instance (COCO results format).
struct EvalPrediction {
  long image_id = 0;
  int class_id = 0;
  float score = 0;
  Rle mask;
};

/// \brief Recall and segmentation quality of the ground truth in one visible-fraction bin.
struct OcclusionBin {
  double lo = 0, hi = 1;
  int objects = 0, found = 0;
  double mean_iou = 0;  ///< of the found ones
};

/// \brief Every number the tool reports.
struct SegmentationReport {
  int images = 0, truths = 0, predictions = 0;
  int correct_segmentations = 0, correct_classes = 0, matched_truths = 0;
  double segmentation_accuracy = 0;  ///< correct segmentations (IoU >= 0.5) / detected objects
  double classification_accuracy = 0;  ///< right class / correct segmentations
  double recall = 0;                 ///< matched truths / all truths
  double recall_visible10 = 0;       ///< the same over truths with visible fraction >= 10 %
  double ap = 0, ap50 = 0, ap75 = 0; ///< COCO mask AP, class mean
  std::map<int, double> class_ap, class_ap50;
  std::vector<OcclusionBin> occlusion;
};

/// \brief Scores `predictions` against `truths`. Only predictions with score >=
/// `min_score` count as detected objects for the thesis's accuracies; AP uses all
/// (at most 100 per image, by score).
SegmentationReport evaluateSegmentation(const std::vector<EvalTruth>& truths,
                                        const std::vector<EvalPrediction>& predictions, double min_score = 0.3);

/// \brief The report as JSON.
std::string reportJson(const SegmentationReport& report, const std::map<int, std::string>& class_names);

/// \brief The report as a markdown table.
std::string reportMarkdown(const SegmentationReport& report, const std::map<int, std::string>& class_names,
                           const std::string& title);

}  // namespace pilepick
