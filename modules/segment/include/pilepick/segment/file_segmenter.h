#pragma once
/// \file
/// \brief Predictions made elsewhere (Detectron2, mmdetection, an earlier run), looked
/// up by image id: lets any framework's masks drive pilepick.
#include <map>

#include "pilepick/segment/segmenter.h"

namespace pilepick {

class FileSegmenter : public Segmenter {
public:
  explicit FileSegmenter(std::map<long, Instances> by_image) : by_image_(std::move(by_image)) {}
  /// \brief The instances recorded for `input.image_id` (none when it has none).
  Instances segment(const SegmentInput& input) override {
    const auto it = by_image_.find(input.image_id);
    return it == by_image_.end() ? Instances{} : it->second;
  }
  std::string name() const override { return "file"; }

private:
  std::map<long, Instances> by_image_;
};

}  // namespace pilepick
