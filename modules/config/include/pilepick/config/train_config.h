#pragma once
/// \file
/// \brief A training run of the full-shape segmenter (configs/train/*.yaml).
#include <cstdint>
#include <string>
#include <vector>

namespace pilepick {

/// \brief What to train on and how. Paths are relative to the working directory.
struct TrainConfig {
  std::string name;
  std::vector<std::string> datasets; ///< COCO-amodal files, trained on together; images relative to each one's folder
  std::string annotation = "full";  ///< "full" (amodal) or "visible" masks to learn
  std::string input = "rgbd";       ///< "rgb", "depth" or "rgbd"
  int input_width = 320, input_height = 240;
  int width = 32;                   ///< channels of the network's first stage
  int epochs = 20;
  int batch = 8;
  double learning_rate = 2e-3;
  double weight_decay = 1e-4;
  std::uint64_t seed = 0;
  std::string model;                ///< where the trained weights go
  std::string checkpoint;           ///< written every epoch, for --resume
  std::string init;                 ///< model whose weights training starts from; empty: random
  int max_images = 0;               ///< 0: all
  /// Weight of the mask loss where another object is seen inside the box: there the full
  /// mask must be inferred, not read off the image. 1: every pixel alike.
  double mask_occluded_weight = 1;
  bool seen_head = false;       ///< the network also learns each object's seen mask
  bool seen_head_only = false;  ///< only the seen head learns; the rest stays init's
  bool seen_pixels = false;     ///< the seen head also looks at each RoI's input pixels
};

/// \brief Reads and validates a training config. Throws InputError.
TrainConfig loadTrainConfig(const std::string& path);

}  // namespace pilepick
