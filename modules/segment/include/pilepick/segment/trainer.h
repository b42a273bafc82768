#pragma once
/// \file
/// \brief Training the full-shape segmenter on annotated images.
#include <functional>
#include <string>
#include <vector>

#include "pilepick/core/image.h"
#include "pilepick/core/mask.h"
#include "pilepick/segment/net_segmenter.h"

namespace pilepick {

/// \brief One training image, already at the network's input size.
struct TrainSample {
  Image<std::uint8_t> rgb;  ///< input_width x input_height x 3
  Image<float> depth;       ///< input size, metres, NaN = no return
  struct Object {
    int class_id;
    Mask mask;  ///< the mask to learn (full or visible), input size
  };
  std::vector<Object> objects;
  /// Which object is seen at each pixel (1 + its index in `objects`, 0: none), input size;
  /// needed only when `TrainSettings::mask_occluded_weight` is not 1 or the shape has a seen
  /// head (NetShape::seen_head), which learns it.
  Image<std::uint8_t> seen_owner;
};

/// \brief Optimisation settings.
struct TrainSettings {
  NetShape shape;
  int epochs = 20;
  int batch = 8;
  double learning_rate = 2e-3;
  double weight_decay = 1e-4;
  std::uint64_t seed = 0;
  int threads = 0;                 ///< 0: all cores
  std::string checkpoint;          ///< one file, written whole after every epoch: weights, optimizer, epochs done; read back by resume
  bool resume = false;
  /// Model file whose weights the training starts from (fine-tuning); its shape must be
  /// `shape`. Empty: random weights. A checkpoint read back by resume takes precedence.
  std::string init;
  /// Weight of the mask loss on the pixels of an object's box where another object is seen
  /// (TrainSample::seen_owner): the hidden parts a full mask must infer, and the occluder's
  /// pixels beyond the object. 1: every pixel alike.
  double mask_occluded_weight = 1;
  /// Train the seen head alone (NetShape::seen_head): every other weight and batch-norm
  /// statistic keeps `init`'s values, so the model detects and masks as `init` does and adds
  /// what it sees of each object. Needs `init`; a head `init` lacks starts as its mask head.
  bool seen_head_only = false;
};

/// \brief Progress of one logged step.
struct TrainStep {
  int epoch = 0, step = 0, steps_per_epoch = 0;
  double heatmap_loss = 0, box_loss = 0, mask_loss = 0, seen_loss = 0;
  double images_per_second = 0;
};

/// \brief Trains and writes the model to `model_path`; `log` is called every few steps.
/// Returns the mean loss of the last epoch. Move the samples in: each is freed once it is
/// turned into tensors, so the set is held in memory once.
double trainNet(std::vector<TrainSample> samples, const TrainSettings& settings, const std::string& model_path,
                const std::function<void(const TrainStep&)>& log = {});

}  // namespace pilepick
