#pragma once
/// \file
/// \brief Predictions in COCO's results format (image_id, category_id, segmentation as
/// RLE, score), so that masks from pilepick and from any other framework can be
/// exchanged. An optional `visible_mask` carries a visible mask too.
#include <string>
#include <vector>

#include "pilepick/core/rle.h"

namespace pilepick {

struct PredictionRecord {
  long image_id = 0;
  int category_id = 0;
  float score = 0;
  Rle mask;     ///< full (amodal) mask
  Rle visible;  ///< empty when absent
};

/// \brief Reads a results file (a JSON list). Throws InputError naming the entry and field.
std::vector<PredictionRecord> readCocoResults(const std::string& path);

/// \brief The records as a results file.
std::string encodeCocoResults(const std::vector<PredictionRecord>& records);

}  // namespace pilepick
