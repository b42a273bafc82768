#include "center_mask_net.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <thread>

#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"

namespace pilepick::net {

namespace F = torch::nn::functional;

int inputChannels(NetInput input) { return input == NetInput::Rgb ? 3 : input == NetInput::Depth ? 1 : 4; }

namespace {

torch::nn::Conv2d conv(int in, int out, int k, int stride = 1, bool bias = false) {
  return torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, k).stride(stride).padding(k / 2).bias(bias));
}

}  // namespace

ConvBnReluImpl::ConvBnReluImpl(int in, int out, int stride) {
  c = register_module("c", conv(in, out, 3, stride));
  b = register_module("b", torch::nn::BatchNorm2d(out));
}

torch::Tensor ConvBnReluImpl::forward(const torch::Tensor& x) { return torch::relu(b(c(x))); }

BlockImpl::BlockImpl(int in, int out, int stride) {
  c1 = register_module("c1", conv(in, out, 3, stride));
  b1 = register_module("b1", torch::nn::BatchNorm2d(out));
  c2 = register_module("c2", conv(out, out, 3));
  b2 = register_module("b2", torch::nn::BatchNorm2d(out));
  if (in != out || stride != 1) {
    skip = register_module("skip", conv(in, out, 1, stride));
    bs = register_module("bs", torch::nn::BatchNorm2d(out));
  }
}

torch::Tensor BlockImpl::forward(const torch::Tensor& x) {
  torch::Tensor y = torch::relu(b1(c1(x)));
  y = b2(c2(y));
  return torch::relu(y + (skip ? bs(skip(x)) : x));
}

CenterMaskNetImpl::CenterMaskNetImpl(const NetShape& s) : shape(s) {
  const int w = s.width, k = static_cast<int>(s.class_ids.size()), f = 2 * w, hc = 3 * w / 2;
  stem = register_module("stem", torch::nn::Sequential(ConvBnRelu(inputChannels(s.input), w, 2)));
  s1 = register_module("s1", torch::nn::Sequential(Block(w, w * 3 / 2, 2), Block(w * 3 / 2, w * 3 / 2, 1)));
  s2 = register_module("s2", torch::nn::Sequential(Block(w * 3 / 2, w * 3, 2), Block(w * 3, w * 3, 1)));
  s3 = register_module("s3", torch::nn::Sequential(Block(w * 3, w * 5, 2), Block(w * 5, w * 5, 1)));
  s4 = register_module("s4", torch::nn::Sequential(Block(w * 5, w * 8, 2), Block(w * 8, w * 8, 1)));
  l1 = register_module("l1", conv(w * 3 / 2, f, 1, 1, true));
  l2 = register_module("l2", conv(w * 3, f, 1, 1, true));
  l3 = register_module("l3", conv(w * 5, f, 1, 1, true));
  l4 = register_module("l4", conv(w * 8, f, 1, 1, true));
  smooth = register_module("smooth", conv(f, f, 3, 1, true));
  head = register_module("head", torch::nn::Sequential(ConvBnRelu(f, hc, 1), ConvBnRelu(hc, hc, 1)));
  heat = register_module("heat", conv(hc, k, 1, 1, true));
  box = register_module("box", conv(hc, 4, 1, 1, true));
  // Mask head: two convolutions on 14 x 14 RoI features, x2 upsampling, one more, and a
  // mask per class (Mask R-CNN's layout, narrower).
  mask_in = register_module("mask_in", torch::nn::Sequential(ConvBnRelu(f, hc, 1), ConvBnRelu(hc, hc, 1)));
  mask_out = register_module("mask_out", torch::nn::Sequential(ConvBnRelu(hc, hc, 1), conv(hc, k, 1, 1, true)));
  // The seen head has the mask head's layout on the same RoI features: a branch of its own,
  // so that it can be trained beside a detector whose outputs stay as they were.
  if (s.seen_head) {
    seen_in = register_module("seen_in", torch::nn::Sequential(ConvBnRelu(f, hc, 1), ConvBnRelu(hc, hc, 1)));
    seen_out = register_module("seen_out", torch::nn::Sequential(ConvBnRelu(hc, hc, 1), conv(hc, k, 1, 1, true)));
  }
  if (s.seen_pixels) {
    if (!s.seen_head) throw std::invalid_argument("net: seen_pixels needs a seen head");
    const int px = 16;
    seen_px = register_module(kSeenPixelParts[0], torch::nn::Sequential(ConvBnRelu(inputChannels(s.input), px, 1), ConvBnRelu(px, px, 1)));
    seen_mix = register_module(kSeenPixelParts[1], torch::nn::Sequential(ConvBnRelu(hc + px, 2 * px, 1)));
    seen_fix = register_module(kSeenPixelParts[2], conv(2 * px, k, 3, 1, true));
  }
  // Start the heatmap near the background rate (focal-loss practice).
  torch::NoGradGuard no_grad;
  heat->bias.fill_(-2.19f);
  box->bias.zero_();
  // The pixels' correction starts at nothing: a seen head trained without them starts as it was.
  if (seen_fix) {
    seen_fix->weight.zero_();
    seen_fix->bias.zero_();
  }
}

CenterMaskNetImpl::Output CenterMaskNetImpl::forward(const torch::Tensor& x) {
  const torch::Tensor c0 = stem->forward(x);
  const torch::Tensor c1 = s1->forward(c0), c2 = s2->forward(c1), c3 = s3->forward(c2), c4 = s4->forward(c3);
  auto up = [](const torch::Tensor& t, const torch::Tensor& like) {
    return F::interpolate(t, F::InterpolateFuncOptions().size(std::vector<int64_t>{like.size(2), like.size(3)}).mode(torch::kNearest));
  };
  torch::Tensor p = l4(c4);
  p = l3(c3) + up(p, c3);
  p = l2(c2) + up(p, c2);
  p = l1(c1) + up(p, c1);
  const torch::Tensor features = torch::relu(smooth(p));
  const torch::Tensor h = head->forward(features);
  return {heat(h), box(h), features};
}

torch::Tensor roiGrid(const torch::Tensor& boxes, int width, int height, int size) {
  // Sample points at the centres of a size x size grid over each box, mapped into the
  // [-1, 1] coordinates of an image `width` x `height` (align_corners = false).
  const auto opts = boxes.options();
  const torch::Tensor t = (torch::arange(size, opts) + 0.5) / size;  // [R]
  const torch::Tensor x0 = boxes.select(1, 0).unsqueeze(1), y0 = boxes.select(1, 1).unsqueeze(1);
  const torch::Tensor x1 = boxes.select(1, 2).unsqueeze(1), y1 = boxes.select(1, 3).unsqueeze(1);
  const torch::Tensor xs = (x0 + (x1 - x0) * t) / width * 2 - 1;   // [N, R]
  const torch::Tensor ys = (y0 + (y1 - y0) * t) / height * 2 - 1;  // [N, R]
  const auto n = boxes.size(0);
  return torch::stack({xs.unsqueeze(1).expand({n, size, size}), ys.unsqueeze(2).expand({n, size, size})}, 3);
}

torch::Tensor CenterMaskNetImpl::overBoxes(const torch::Tensor& maps, const torch::Tensor& boxes, const torch::Tensor& batch_index,
                                          int size) const {
  return F::grid_sample(maps.index_select(0, batch_index), roiGrid(boxes, shape.input_width, shape.input_height, size),
                        F::GridSampleFuncOptions().mode(torch::kBilinear).align_corners(false));
}

torch::Tensor CenterMaskNetImpl::rois(const torch::Tensor& features, const torch::Tensor& boxes,
                                      const torch::Tensor& batch_index) {
  return overBoxes(features, boxes, batch_index, kRoiFeatures);
}

namespace {

torch::Tensor upToMask(const torch::Tensor& t) {
  return F::interpolate(t, F::InterpolateFuncOptions().size(std::vector<int64_t>{kRoi, kRoi}).mode(torch::kBilinear).align_corners(false));
}

}  // namespace

torch::Tensor CenterMaskNetImpl::fullMasks(const torch::Tensor& r) { return mask_out->forward(upToMask(mask_in->forward(r))); }

torch::Tensor CenterMaskNetImpl::seenMasks(const torch::Tensor& r, const torch::Tensor& input, const torch::Tensor& boxes,
                                          const torch::Tensor& batch_index) {
  if (!shape.seen_head) throw std::logic_error("seenMasks: the model has no seen head");
  const torch::Tensor up = upToMask(seen_in->forward(r));
  const torch::Tensor logits = seen_out->forward(up);
  if (!shape.seen_pixels) return logits;
  const torch::Tensor pixels = seen_px->forward(overBoxes(input, boxes, batch_index, kRoi));
  return logits + seen_fix(seen_mix->forward(torch::cat({up, pixels}, 1)));
}

torch::Tensor CenterMaskNetImpl::masks(const torch::Tensor& features, const torch::Tensor& boxes,
                                       const torch::Tensor& batch_index) {
  return fullMasks(rois(features, boxes, batch_index));
}

std::vector<std::shared_ptr<torch::nn::Module>> CenterMaskNetImpl::seenHeadParts() {
  std::vector<std::shared_ptr<torch::nn::Module>> parts;
  if (shape.seen_head) parts = {seen_in.ptr(), seen_out.ptr()};
  if (shape.seen_pixels) parts.insert(parts.end(), {seen_px.ptr(), seen_mix.ptr(), seen_fix.ptr()});
  return parts;
}

std::vector<torch::Tensor> CenterMaskNetImpl::seenHeadParameters() {
  std::vector<torch::Tensor> p;
  for (const auto& part : seenHeadParts()) {
    const std::vector<torch::Tensor> own = part->parameters();
    p.insert(p.end(), own.begin(), own.end());
  }
  return p;
}

void CenterMaskNetImpl::trainSeenHeadOnly() {
  eval();
  for (const auto& part : seenHeadParts()) part->train();
}

torch::Tensor inputTensor(const NetShape& s, const Image<std::uint8_t>* rgb, const Image<float>* depth) {
  const int w = s.input_width, h = s.input_height;
  std::vector<torch::Tensor> planes;
  if (s.input != NetInput::Depth) {
    if (!rgb || rgb->width != w || rgb->height != h) throw std::invalid_argument("net: RGB image missing or not at input size");
    torch::Tensor t = torch::from_blob(const_cast<std::uint8_t*>(rgb->data.data()), {h, w, 3}, torch::kUInt8);
    planes.push_back((t.permute({2, 0, 1}).to(torch::kFloat32) / 255.0 - 0.5) / 0.25);
  }
  if (s.input != NetInput::Rgb) {
    if (!depth || depth->width != w || depth->height != h) throw std::invalid_argument("net: depth image missing or not at input size");
    torch::Tensor d = torch::from_blob(const_cast<float*>(depth->data.data()), {1, h, w}, torch::kFloat32).clone();
    d = torch::nan_to_num(d, 0.0, 0.0, 0.0);
    // Depth about the working distance; no return reads as the far background.
    planes.push_back(torch::where(d > 0, (d - 0.55) / 0.15, torch::full_like(d, 2.0)));
  }
  return torch::cat(planes, 0).unsqueeze(0).contiguous();
}

void writeModel(CenterMaskNet& model, torch::serialize::OutputArchive& archive) {
  model->save(archive);
  const NetShape& s = model->shape;
  // 20201 plus the number of flags after the width: the seen head (20202), then its pixels
  // (20203). Each model is written in the oldest version that holds it, so that its file
  // reads anywhere it did.
  const int64_t flags = s.seen_pixels ? 2 : s.seen_head ? 1 : 0;
  std::vector<int64_t> meta = {20201 + flags, static_cast<int64_t>(s.input), s.input_width, s.input_height, s.width};
  meta.insert(meta.end(), flags, 1);  // the pixels need the seen head: every flag is set
  for (int id : s.class_ids) meta.push_back(id);
  archive.write("pilepick_meta", torch::tensor(meta, torch::kInt64));
}

void saveArchive(torch::serialize::OutputArchive& archive, const std::string& path) {
  std::ostringstream bytes;
  archive.save_to(bytes);
  writeFileAtomically(path, bytes.str());
}

void saveModel(CenterMaskNet& model, const std::string& path) {
  torch::serialize::OutputArchive archive;
  writeModel(model, archive);
  saveArchive(archive, path);
}

CenterMaskNet readModel(torch::serialize::InputArchive& archive, const std::string& path) {
  constexpr int64_t kMaxModelClasses = 256;
  torch::Tensor meta;
  // Every number is bounded before a network is built from it: a file's shape must not
  // ask for more memory than any model pilepick trains.
  if (!archive.try_read("pilepick_meta", meta) || meta.dim() != 1 || meta.scalar_type() != torch::kInt64 ||
      meta.numel() < 6 || meta.numel() > 5 + 2 + kMaxModelClasses)
    throw InputError(path, "pilepick_meta", "not a pilepick segmenter model");
  const auto m = meta.accessor<int64_t, 1>();
  const int64_t flags = m[0] - 20201;
  if (flags < 0 || flags > 2 || meta.numel() < 6 + flags) throw InputError(path, "pilepick_meta", "not a pilepick segmenter model");
  auto bounded = [&](int64_t v, int64_t lo, int64_t hi, const char* what) {
    if (v < lo || v > hi)
      throw InputError(path, "pilepick_meta", std::string(what) + " " + std::to_string(v) + " is outside " +
                                                  std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<int>(v);
  };
  NetShape s;
  s.input = static_cast<NetInput>(bounded(m[1], 0, 2, "input kind"));
  s.input_width = bounded(m[2], 32, 2048, "input width");
  s.input_height = bounded(m[3], 16, 2048, "input height");
  s.width = bounded(m[4], 1, 256, "width");
  s.seen_head = flags >= 1 && m[5] != 0;
  s.seen_pixels = flags >= 2 && m[6] != 0;
  const int64_t first_class = 5 + flags;
  if (s.seen_pixels && !s.seen_head) throw InputError(path, "pilepick_meta", "a seen head's pixels without a seen head");
  for (int64_t i = first_class; i < meta.numel(); ++i) s.class_ids.push_back(bounded(m[i], 0, 1 << 20, "class id"));
  CenterMaskNet model(s);
  try {
    model->load(archive);
  } catch (const std::exception& e) {
    throw InputError(path, "weights", std::string("do not fit the architecture (") + e.what() + ")");
  }
  model->eval();
  return model;
}

CenterMaskNet loadModel(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path, "", "no such model file");
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const std::exception&) {
    throw InputError(path, "", "not a pilepick model file (cannot be read as a libtorch archive)");
  }
  return readModel(archive, path);
}

}  // namespace pilepick::net
