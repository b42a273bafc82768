#include "pilepick/segment/net_segmenter.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "center_mask_net.h"
#include "pilepick/core/error.h"
#include "pilepick/core/resize.h"

namespace pilepick {

namespace F = torch::nn::functional;

namespace {
constexpr int kInferenceThreads = 2;
}  // namespace

std::vector<std::string> modelFiles(const std::string& models) {
  std::vector<std::string> files;
  for (std::size_t from = 0; from <= models.size();) {
    const std::size_t comma = std::min(models.find(',', from), models.size());
    files.push_back(models.substr(from, comma - from));
    from = comma + 1;
  }
  return files;
}

struct NetSegmenter::Impl {
  std::vector<net::CenterMaskNet> models;  // the first one's grid is the ensemble's
  NetDecode decode;
};

NetSegmenter::NetSegmenter(const std::string& model_paths, const NetDecode& decode) : impl_(std::make_unique<Impl>()) {
  torch::set_num_threads(kInferenceThreads);  // here, before any thread segments with it
  for (const std::string& file : modelFiles(model_paths)) impl_->models.push_back(net::loadModel(file));
  const NetShape& first = impl_->models.front()->shape;
  for (const net::CenterMaskNet& m : impl_->models) {
    const NetShape& s = m->shape;
    if (s.input != first.input || s.class_ids != first.class_ids)
      throw InputError(model_paths, "", "the models of an ensemble must see the same channels and detect the same classes");
    // Equal aspect ratios keep one box scale for both image axes.
    if (s.input_width * first.input_height != s.input_height * first.input_width)
      throw InputError(model_paths, "", "the models of an ensemble must have inputs of one aspect ratio");
  }
  impl_->decode = decode;
  if (decode.views != 1 && decode.views != 2 && decode.views != 4)
    throw std::invalid_argument("net segmenter: views must be 1, 2 or 4, not " + std::to_string(decode.views));
}

NetSegmenter::~NetSegmenter() = default;

const NetShape& NetSegmenter::shape() const { return impl_->models.front()->shape; }

namespace {

float boxIou(const std::array<float, 4>& a, const std::array<float, 4>& b) {
  const float ix = std::max(0.f, std::min(a[2], b[2]) - std::max(a[0], b[0]));
  const float iy = std::max(0.f, std::min(a[3], b[3]) - std::max(a[1], b[1]));
  const float inter = ix * iy;
  const float uni = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter;
  return uni > 0 ? inter / uni : 0.f;
}

}  // namespace

// The heatmaps and box maps of the ensemble, averaged over its models and views on the
// first model's grid, and each model's features for the mask head.
struct NetForward {
  torch::Tensor heat;   // [K, h, w]
  torch::Tensor boxes;  // [4, h, w] log distances l, t, r, b
  std::vector<torch::Tensor> features;
  std::vector<torch::Tensor> inputs;  // each model's input views, for a seen head that sees pixels
  int out_w = 0, out_h = 0;  // the image's size, where the masks are pasted
};

namespace {

// View v mirrors the image left-right when bit 0 is set, top-bottom when bit 1 is.
torch::Tensor unflip(const torch::Tensor& t, int v, int64_t x_dim, int64_t y_dim) {
  std::vector<int64_t> dims;
  if (v & 1) dims.push_back(x_dim);
  if (v & 2) dims.push_back(y_dim);
  return dims.empty() ? t : t.flip(dims);
}

}  // namespace

Instances NetSegmenter::segment(const SegmentInput& in) { return decode(*forward(in), in.wanted_class); }

std::shared_ptr<const NetForward> NetSegmenter::forward(const SegmentInput& in) {
  const NetShape& s = shape();
  const NetDecode& d = impl_->decode;
  const Image<std::uint8_t>* rgb = in.rgb && !in.rgb->empty() ? in.rgb : nullptr;
  const Image<float>* depth = in.depth && !in.depth->empty() ? in.depth : nullptr;
  if (s.input != NetInput::Depth && !rgb) throw std::invalid_argument("net segmenter: the model needs an RGB image");
  if (s.input != NetInput::Rgb && !depth) throw std::invalid_argument("net segmenter: the model needs a depth image");
  const int out_w = rgb ? rgb->width : depth->width, out_h = rgb ? rgb->height : depth->height;

  torch::NoGradGuard no_grad;
  // OpenMP keeps the count per calling thread, and others may have changed it: see the header.
  if (torch::get_num_threads() != kInferenceThreads) torch::set_num_threads(kInferenceThreads);
  const int views = d.views;
  // Each model of an ensemble sees the image at its own input size; its heatmap and boxes
  // are brought to the first model's grid (cell centres align under align_corners = false),
  // its box distances to the first model's pixels.
  auto& models = impl_->models;
  std::vector<torch::Tensor> features(models.size()), inputs(models.size());
  torch::Tensor heat, boxes;  // [K, h, w], [4, h, w] log distances l, t, r, b
  for (std::size_t m = 0; m < models.size(); ++m) {
    const NetShape& ms = models[m]->shape;
    const Image<std::uint8_t> small_rgb = rgb ? resizeRgb(*rgb, ms.input_width, ms.input_height) : Image<std::uint8_t>();
    const Image<float> small_depth = depth ? resizeDepth(*depth, ms.input_width, ms.input_height) : Image<float>();
    const torch::Tensor x = net::inputTensor(ms, rgb ? &small_rgb : nullptr, depth ? &small_depth : nullptr);
    std::vector<torch::Tensor> batch;
    for (int v = 0; v < views; ++v) batch.push_back(unflip(x, v, 3, 2));
    inputs[m] = torch::cat(batch, 0);
    const auto out = models[m]->forward(inputs[m]);
    torch::Tensor h = torch::zeros_like(out.heatmap[0]), b = torch::zeros_like(out.boxes[0]);
    for (int v = 0; v < views; ++v) {
      // A mirrored view's left distance is the right one here, its top the bottom.
      const torch::Tensor order = torch::tensor({v & 1 ? 2 : 0, v & 2 ? 3 : 1, v & 1 ? 0 : 2, v & 2 ? 1 : 3}, torch::kInt64);
      h += unflip(torch::sigmoid(out.heatmap[v]), v, 2, 1);
      b += unflip(out.boxes[v], v, 2, 1).index_select(0, order);
    }
    if (m > 0) {
      const auto grid = F::InterpolateFuncOptions().size(std::vector<int64_t>{heat.size(1), heat.size(2)})
                            .mode(torch::kBilinear).align_corners(false);
      h = F::interpolate(h.unsqueeze(0), grid)[0];
      b = F::interpolate(b.unsqueeze(0), grid)[0] + views * std::log(double(s.input_width) / ms.input_width);
    }
    heat = m ? heat + h : h;
    boxes = m ? boxes + b : b;
    features[m] = out.features;
  }
  heat /= views * static_cast<double>(models.size());
  boxes /= views * static_cast<double>(models.size());
  auto f = std::make_shared<NetForward>();
  f->heat = std::move(heat);
  f->boxes = std::move(boxes);
  f->features = std::move(features);
  f->inputs = std::move(inputs);
  f->out_w = out_w;
  f->out_h = out_h;
  return f;
}

Instances NetSegmenter::decode(const NetForward& f, int wanted_class) { return decodePass(f, wanted_class, nullptr); }

Instances NetSegmenter::fainter(const NetForward& f, const Instances& decoded, float down_to, const PixelBox& region) {
  const Faint faint{&decoded, down_to, region};
  return decodePass(f, 0, &faint);
}

Instances NetSegmenter::decodePass(const NetForward& f, int wanted_class, const Faint* faint) {
  const NetShape& s = shape();
  const NetDecode& d = impl_->decode;
  const int views = d.views;
  const torch::Tensor& heat = f.heat;
  const torch::Tensor& boxes = f.boxes;
  const int out_w = f.out_w, out_h = f.out_h;
  torch::NoGradGuard no_grad;
  if (torch::get_num_threads() != kInferenceThreads) torch::set_num_threads(kInferenceThreads);
  auto& models = impl_->models;
  const torch::Tensor peaks = heat * (heat == F::max_pool2d(heat.unsqueeze(0), F::MaxPool2dFuncOptions(3).stride(1).padding(1))[0]);
  const auto k = std::min<int64_t>(d.max_instances * 2, peaks.numel());
  const auto [scores, flat] = peaks.flatten().topk(k);
  const int64_t hw = heat.size(1) * heat.size(2), w = heat.size(2);

  struct Candidate {
    int k;
    float score;
    std::array<float, 4> box;  // input pixels
  };
  std::vector<Candidate> kept;
  const float others = faint ? std::min(d.score_threshold, faint->down_to) : d.score_threshold;
  const float lowest = wanted_class > 0 ? std::min(others, d.wanted_score) : others;
  for (int64_t i = 0; i < k && static_cast<int>(kept.size()) < d.max_instances; ++i) {
    const float score = scores[i].item<float>();
    if (score < lowest) break;
    const int64_t idx = flat[i].item<int64_t>();
    const int cls = static_cast<int>(idx / hw);
    if (score < others && s.class_ids[cls] != wanted_class) continue;
    const int64_t y = (idx % hw) / w, xx = idx % w;
    const torch::Tensor ltrb = torch::exp(boxes.index({torch::indexing::Slice(), y, xx})) * net::kBoxUnit;
    const float cx = (xx + 0.5f) * net::kStride, cy = (y + 0.5f) * net::kStride;
    std::array<float, 4> b = {cx - ltrb[0].item<float>(), cy - ltrb[1].item<float>(), cx + ltrb[2].item<float>(),
                              cy + ltrb[3].item<float>()};
    b[0] = std::clamp(b[0], 0.f, float(s.input_width));
    b[2] = std::clamp(b[2], 0.f, float(s.input_width));
    b[1] = std::clamp(b[1], 0.f, float(s.input_height));
    b[3] = std::clamp(b[3], 0.f, float(s.input_height));
    if (b[2] - b[0] < 2 || b[3] - b[1] < 2) continue;
    // Peaks of the same class on one object: keep the strongest.
    bool duplicate = false;
    for (const Candidate& c : kept) duplicate |= c.k == cls && boxIou(c.box, b) > 0.7f;
    if (!duplicate) kept.push_back({cls, score, b});
  }
  const float sx = static_cast<float>(out_w) / s.input_width, sy = static_cast<float>(out_h) / s.input_height;
  // A candidate's masks are pasted inside its box: one that misses the region has no pixel there.
  auto pasted = [&](const Candidate& c) {  // u0, v0, u1, v1: image pixels, the ends excluded
    return std::array<int, 4>{std::max(0, static_cast<int>(std::floor(c.box[0] * sx))),
                              std::max(0, static_cast<int>(std::floor(c.box[1] * sy))),
                              std::min(out_w, static_cast<int>(std::ceil(c.box[2] * sx))),
                              std::min(out_h, static_cast<int>(std::ceil(c.box[3] * sy)))};
  };
  if (faint) {
    // The stronger candidates are decoded already: only the faint ones meeting the region
    // get masks.
    const PixelBox& r = faint->region;
    kept.erase(std::remove_if(kept.begin(), kept.end(),
                              [&](const Candidate& c) {
                                const std::array<int, 4> q = pasted(c);
                                return c.score >= d.score_threshold || q[0] >= r.x + r.width || q[2] <= r.x ||
                                       q[1] >= r.y + r.height || q[3] <= r.y;
                              }),
               kept.end());
  }
  Instances result;
  if (kept.empty()) return result;
  std::vector<float> flat_boxes;
  for (const Candidate& c : kept) flat_boxes.insert(flat_boxes.end(), c.box.begin(), c.box.end());
  const torch::Tensor box_t = torch::tensor(flat_boxes).view({static_cast<int64_t>(kept.size()), 4});
  const auto n_kept = box_t.size(0);
  // Seen masks when every model of the ensemble has a seen head and the decode wants them.
  bool seen = d.seen_threshold < 1;
  for (const net::CenterMaskNet& m : models) seen = seen && m->shape.seen_head;
  torch::Tensor logits, seen_logits;
  for (std::size_t m = 0; m < models.size(); ++m) {
    // The box in this model's input pixels; the mask's RoI frame is the same for all.
    const NetShape& ms = models[m]->shape;
    const float scale = static_cast<float>(ms.input_width) / s.input_width;
    const torch::Tensor x0 = box_t.select(1, 0) * scale, y0 = box_t.select(1, 1) * scale;
    const torch::Tensor x1 = box_t.select(1, 2) * scale, y1 = box_t.select(1, 3) * scale;
    const float Wm = static_cast<float>(ms.input_width), Hm = static_cast<float>(ms.input_height);
    for (int v = 0; v < views; ++v) {
      const torch::Tensor in_view = torch::stack({v & 1 ? Wm - x1 : x0, v & 2 ? Hm - y1 : y0, v & 1 ? Wm - x0 : x1, v & 2 ? Hm - y0 : y1}, 1);
      const torch::Tensor batch_index = torch::full({n_kept}, v, torch::kInt64);
      const torch::Tensor rois = models[m]->rois(f.features[m], in_view, batch_index);
      const torch::Tensor l = unflip(models[m]->fullMasks(rois), v, 3, 2);
      logits = logits.defined() ? logits + l : l;
      if (!seen) continue;
      const torch::Tensor sl = unflip(models[m]->seenMasks(rois, f.inputs[m], in_view, batch_index), v, 3, 2);
      seen_logits = seen_logits.defined() ? seen_logits + sl : sl;
    }
  }
  logits /= views * static_cast<double>(models.size());
  if (seen) seen_logits /= views * static_cast<double>(models.size());
  for (std::size_t n = 0; n < kept.size(); ++n) {
    const Candidate& c = kept[n];
    Instance inst;
    inst.class_id = s.class_ids[c.k];
    inst.score = c.score;
    const bool sure = d.sure_threshold > d.mask_threshold;
    // Paste: each image pixel inside the box samples the kRoi x kRoi map bilinearly.
    const float bw = c.box[2] - c.box[0], bh = c.box[3] - c.box[1];
    const std::array<int, 4> q = pasted(c);
    const int u0 = q[0], v0 = q[1], u1 = q[2], v1 = q[3];
    auto paste = [&](const torch::Tensor& map, const std::vector<std::pair<Mask*, float>>& into) {
      const torch::Tensor prob = torch::sigmoid(map[static_cast<int64_t>(n)][c.k]).contiguous();
      const float* p = prob.data_ptr<float>();
      for (const auto& [mask, threshold] : into) *mask = Mask(out_w, out_h);
      for (int v = v0; v < v1; ++v) {
        const float gy = std::clamp(((v + 0.5f) / sy - c.box[1]) / bh * net::kRoi - 0.5f, 0.f, net::kRoi - 1.f);
        const int y0 = static_cast<int>(gy), y1 = std::min(y0 + 1, net::kRoi - 1);
        const float fy = gy - y0;
        for (int u = u0; u < u1; ++u) {
          const float gx = std::clamp(((u + 0.5f) / sx - c.box[0]) / bw * net::kRoi - 0.5f, 0.f, net::kRoi - 1.f);
          const int x0 = static_cast<int>(gx), x1 = std::min(x0 + 1, net::kRoi - 1);
          const float fx = gx - x0;
          const float value = (1 - fy) * ((1 - fx) * p[y0 * net::kRoi + x0] + fx * p[y0 * net::kRoi + x1]) +
                              fy * ((1 - fx) * p[y1 * net::kRoi + x0] + fx * p[y1 * net::kRoi + x1]);
          for (const auto& [mask, threshold] : into) mask->at(u, v) = value > threshold;
        }
      }
    };
    if (sure) paste(logits, {{&inst.full, d.mask_threshold}, {&inst.sure, d.sure_threshold}});
    else paste(logits, {{&inst.full, d.mask_threshold}});
    if (seen) {
      // What the camera sees of an object is part of its full shape, and sure.
      paste(seen_logits, {{&inst.visible, d.seen_threshold}});
      for (std::size_t p = 0; p < inst.visible.data.size(); ++p)
        if (inst.visible.data[p]) {
          inst.full.data[p] = 1;
          if (sure) inst.sure.data[p] = 1;
        }
    }
    inst.box = boundingBox(inst.full);
    if (inst.box.width > 0) result.push_back(std::move(inst));
  }
  if (wanted_class > 0 && d.wanted_first_below > 0.f) result = wantedFirst(std::move(result), wanted_class, d.wanted_first_below);
  if (!faint) return withoutRepeats(std::move(result), d.mask_nms_iou);
  // Behind the decoded ones, which repeat none of each other, as one decoding of them all
  // would order them.
  Instances all = *faint->decoded;
  const std::size_t stronger = all.size();
  for (Instance& i : result) all.push_back(std::move(i));
  all = withoutRepeats(std::move(all), d.mask_nms_iou);
  return Instances(std::make_move_iterator(all.begin() + static_cast<std::ptrdiff_t>(stronger)), std::make_move_iterator(all.end()));
}

}  // namespace pilepick
