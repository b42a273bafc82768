#pragma once
// The network behind NetSegmenter (private: keeps libtorch out of public headers).
#include <torch/torch.h>

#include "pilepick/core/image.h"
#include "pilepick/segment/net_segmenter.h"

namespace pilepick::net {

constexpr int kStride = 4;      // output stride of the heatmap and the mask features
constexpr int kRoi = 28;        // mask resolution per instance
constexpr int kRoiFeatures = 14;  // RoI-aligned feature resolution, upsampled x2 to kRoi
constexpr float kBoxUnit = 16;  // box distances are exp(output) x kBoxUnit input pixels

int inputChannels(NetInput input);

/// The parts the seen head's pixels add (shape.seen_pixels), by their module names.
inline constexpr const char* kSeenPixelParts[] = {"seen_px", "seen_mix", "seen_fix"};

/// 3x3 convolution, batch norm, ReLU.
struct ConvBnReluImpl : torch::nn::Module {
  ConvBnReluImpl(int in, int out, int stride);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Conv2d c{nullptr};
  torch::nn::BatchNorm2d b{nullptr};
};
TORCH_MODULE(ConvBnRelu);

/// Residual basic block (two 3x3 convolutions).
struct BlockImpl : torch::nn::Module {
  BlockImpl(int in, int out, int stride);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Conv2d c1{nullptr}, c2{nullptr}, skip{nullptr};
  torch::nn::BatchNorm2d b1{nullptr}, b2{nullptr}, bs{nullptr};
};
TORCH_MODULE(Block);

/// Backbone + feature pyramid + centre heatmap, box and mask heads.
struct CenterMaskNetImpl : torch::nn::Module {
  explicit CenterMaskNetImpl(const NetShape& shape);

  struct Output {
    torch::Tensor heatmap;  // [B, K, H/4, W/4] logits
    torch::Tensor boxes;    // [B, 4, H/4, W/4] log distances l, t, r, b
    torch::Tensor features; // [B, F, H/4, W/4] for the mask head
  };
  Output forward(const torch::Tensor& x);
  /// RoI-aligned features [N, F, kRoiFeatures, kRoiFeatures] for boxes [N, 4] (x0, y0, x1,
  /// y1 in input pixels) of batch images `batch_index` [N].
  torch::Tensor rois(const torch::Tensor& features, const torch::Tensor& boxes, const torch::Tensor& batch_index);
  /// Full-mask logits [N, K, kRoi, kRoi] of RoI features.
  torch::Tensor fullMasks(const torch::Tensor& rois);
  /// Seen-mask logits [N, K, kRoi, kRoi] of RoI features `rois` of boxes [N, 4] in batch
  /// images `batch_index` [N] of `input` [B, C, H, W]: the part of the object the camera sees.
  /// Only when shape.seen_head; the input's pixels over the boxes when shape.seen_pixels.
  torch::Tensor seenMasks(const torch::Tensor& rois, const torch::Tensor& input, const torch::Tensor& boxes,
                          const torch::Tensor& batch_index);
  /// fullMasks(rois(features, boxes, batch_index)).
  torch::Tensor masks(const torch::Tensor& features, const torch::Tensor& boxes, const torch::Tensor& batch_index);
  /// Maps [B, C, H, W] sampled bilinearly on a size x size grid over boxes [N, 4] (input
  /// pixels) of batch images `batch_index` [N]: [N, C, size, size].
  torch::Tensor overBoxes(const torch::Tensor& maps, const torch::Tensor& boxes, const torch::Tensor& batch_index, int size) const;
  /// The seen head's parts (empty without one) and their parameters.
  std::vector<std::shared_ptr<torch::nn::Module>> seenHeadParts();
  std::vector<torch::Tensor> seenHeadParameters();
  /// Training mode for the seen head alone; the rest keeps its batch-norm statistics.
  void trainSeenHeadOnly();

  NetShape shape;
  torch::nn::Sequential stem{nullptr}, s1{nullptr}, s2{nullptr}, s3{nullptr}, s4{nullptr};
  torch::nn::Conv2d l1{nullptr}, l2{nullptr}, l3{nullptr}, l4{nullptr}, smooth{nullptr};
  torch::nn::Sequential head{nullptr}, mask_in{nullptr}, mask_out{nullptr};
  torch::nn::Sequential seen_in{nullptr}, seen_out{nullptr};  // shape.seen_head only
  // shape.seen_pixels only: the RoI's pixels, mixed with the seen head's features, correct
  // its logits.
  torch::nn::Sequential seen_px{nullptr}, seen_mix{nullptr};
  torch::nn::Conv2d seen_fix{nullptr};
  torch::nn::Conv2d heat{nullptr}, box{nullptr};
};
TORCH_MODULE(CenterMaskNet);

/// The network's input tensor [1, C, h, w] for an image pair already at input size.
torch::Tensor inputTensor(const NetShape& shape, const Image<std::uint8_t>* rgb, const Image<float>* depth);

/// Writes / reads model weights with the shape, so that a model file is self-describing.
/// saveModel writes the whole file at once (writeFileAtomically): a killed run leaves the
/// old file or the new one, never half of one.
void saveModel(CenterMaskNet& model, const std::string& path);
CenterMaskNet loadModel(const std::string& path);
/// The same inside an archive (a checkpoint holds one beside its optimizer); `path` names
/// the file in errors.
void writeModel(CenterMaskNet& model, torch::serialize::OutputArchive& archive);
CenterMaskNet readModel(torch::serialize::InputArchive& archive, const std::string& path);

/// Writes `archive` to `path` with writeFileAtomically.
void saveArchive(torch::serialize::OutputArchive& archive, const std::string& path);

/// Box-aligned sampling grid [N, size, size, 2] in grid_sample's [-1, 1] coordinates.
torch::Tensor roiGrid(const torch::Tensor& boxes, int width, int height, int size = kRoi);

}  // namespace pilepick::net
