#pragma once
/// \file
/// \brief The learned full-shape segmenter: a CenterNet-style anchor-free detector on a
/// residual backbone with a feature pyramid, and a Mask R-CNN-style mask head on
/// RoI-aligned features (bilinear grid sampling), trained in C++ with libtorch.
/// Zhou et al., "Objects as Points", 2019; He et al., "Mask R-CNN", 2017.
#include <memory>
#include <string>
#include <vector>

#include "pilepick/segment/segmenter.h"

namespace pilepick {

/// \brief Which image channels the network sees.
enum class NetInput { Rgb, Depth, Rgbd };

/// \brief The architecture's size parameters, stored with the weights.
struct NetShape {
  NetInput input = NetInput::Rgbd;
  int input_width = 320;   ///< images are resized to this before the network
  int input_height = 240;
  int width = 32;          ///< channels of the first stage; later stages grow from it
  std::vector<int> class_ids;  ///< output channel k detects class class_ids[k]
  /// \brief Whether the network also predicts each object's seen mask, the part of it the
  /// camera sees (Instance::visible), beside its full mask.
  bool seen_head = false;
  /// \brief Whether the seen head also looks at the input pixels of each RoI at mask
  /// resolution: where touching objects meet, the depth steps and the colour changes finer
  /// than the stride-4 features resolve.
  bool seen_pixels = false;
};

/// \brief Inference settings.
struct NetDecode {
  float score_threshold = 0.3f;
  /// \brief Detections of SegmentInput::wanted_class are kept down to this score: when the
  /// robot knows what it looks for, a faint sign of it is worth more than none: even a
  /// detection too faint to outline the target well tells under what it lies. Lower, false
  /// detections are grasped where the target is hidden; higher, visible targets are swept
  /// over (the choice: docs/decision-maker-log.md).
  float wanted_score = 0.05f;
  /// \brief When looking for SegmentInput::wanted_class, its detections go before the other
  /// classes' that score below this in the mask NMS (mask_nms_iou): on pixels the net is
  /// unsure of, the class the robot looks for wins. 0: score order alone.
  float wanted_first_below = 0.f;
  int max_instances = 50;
  float mask_threshold = 0.5f;
  /// \brief Above mask_threshold, the probability above which a full mask is sure (see
  /// Instance::sure); at or below it no sure mask is made.
  float sure_threshold = 0.5f;
  /// \brief A detection whose full mask overlaps a stronger one's (any class) by more than
  /// this IoU is the same object seen twice and is dropped; 1 keeps all.
  float mask_nms_iou = 0.7f;
  /// \brief A model with a seen head (NetShape::seen_head): the probability above which the
  /// camera sees its object at a pixel (Instance::visible, added to the full mask and its
  /// sure part). 1 or more: the seen head is not used.
  float seen_threshold = 0.5f;
  /// \brief Views averaged (heatmaps, boxes and masks): 1 the image alone, 2 with its
  /// left-right mirror image, 4 with its top-bottom and both-ways mirror images too.
  int views = 2;
};

/// \brief The files of a model list: one model file, or an ensemble's joined by ','.
std::vector<std::string> modelFiles(const std::string& models);

/// \brief What the network computed for one image (NetSegmenter::forward), to decode once
/// or more: a second look for a wanted class needs no second pass through the network.
struct NetForward;

/// \brief Runs a trained model file.
class NetSegmenter : public Segmenter {
public:
  /// \brief Loads a model written by trainNet(), or an ensemble: several model files joined
  /// by ',' whose heatmaps, boxes and masks are averaged on the first one's grid (each model
  /// sees the image at its own input size; channels, classes and aspect ratio must agree).
  /// Throws InputError when a file is not a model, or the models do not agree.
  /// Inference always runs on two libtorch threads, whatever the machine and the callers'
  /// threads: its CPU kernels split their sums by the thread count, so the masks would
  /// differ in their last bits from one count to the next.
  explicit NetSegmenter(const std::string& model_paths, const NetDecode& decode = {});
  ~NetSegmenter() override;
  /// \brief decode(*forward(input), input.wanted_class).
  Instances segment(const SegmentInput& input) override;
  /// \brief The network's heatmaps, box maps and features for `input`'s images. Throws
  /// std::invalid_argument when an image the model needs is missing.
  std::shared_ptr<const NetForward> forward(const SegmentInput& input);
  /// \brief The instances of a forward pass of this segmenter, those of `wanted_class` (> 0)
  /// kept down to NetDecode::wanted_score; the same as segment() on the pass's input.
  Instances decode(const NetForward& forward, int wanted_class);
  /// \brief What decoding the pass with every class down to `down_to` adds to `decoded`
  /// (decode(forward, 0)) inside `region` (image pixels): the detections scoring below
  /// NetDecode::score_threshold whose masks meet the region and repeat neither a decoded
  /// instance nor a stronger one of them, strongest first. Only they get masks.
  Instances fainter(const NetForward& forward, const Instances& decoded, float down_to, const PixelBox& region);
  std::string name() const override { return "net"; }
  const NetShape& shape() const;

private:
  struct Faint {
    const Instances* decoded;
    float down_to;
    PixelBox region;
  };
  Instances decodePass(const NetForward& forward, int wanted_class, const Faint* faint);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pilepick
