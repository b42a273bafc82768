#pragma once
/// \file
/// \brief `pilepick eval-occlusion`: predicted occlusion graphs against the renderer's truth
/// on a generated COCO-amodal dataset.
#include <string>

#include "pilepick/evaluate/occlusion_eval.h"
#include "pilepick/pipeline/perception_defaults.h"

namespace pilepick {

/// \brief One scoring run.
struct OcclusionEvalJob {
  std::string ground_truth;      ///< COCO-amodal JSON (with depth) of generated piles
  std::string segmenter = "oracle";  ///< oracle: the true full masks (no visible ones); net: the learned model
  std::string model;             ///< for net
  float score_threshold = 0.3f;
  float mask_threshold = kPerceptionMaskThreshold;  ///< for net: where its full masks end, as perception cuts them
  int limit = 0;                 ///< images scored; 0 = all
  int threads = 0;               ///< images scored at once (0: one per core); the tally does not depend on it
};

/// \brief Scores every image. The true graph comes from the true full masks and the
/// renderer's visible masks through the same edge rule as the prediction; a predicted
/// instance stands for the true object its full mask overlaps with IoU >= 0.5 (greedy by
/// score). Throws InputError on bad files.
OcclusionTally evaluateOcclusion(const OcclusionEvalJob& job);

}  // namespace pilepick
