#include "pilepick/segment/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include "center_mask_net.h"
#include "pilepick/core/error.h"
#include "pilepick/core/random.h"

namespace pilepick {

namespace F = torch::nn::functional;

namespace {

// One object of a sample, as the losses need it.
struct Target {
  int k;                       // output channel
  std::array<float, 4> box;    // x0, y0, x1, y1 in input pixels of the mask's bounding box
  torch::Tensor mask;          // [H, W] uint8: a quarter of float's memory, made float per batch
  int owner;                   // its id in Prepared::seen_owner
};

struct Prepared {
  torch::Tensor input;         // [C, H, W]
  std::vector<Target> targets;
  torch::Tensor seen_owner;    // [H, W] uint8, TrainSample::seen_owner; undefined when unused
};

Prepared prepare(const TrainSample& s, const NetShape& shape) {
  Prepared p;
  p.input = net::inputTensor(shape, &s.rgb, &s.depth)[0].clone();
  if (!s.seen_owner.empty())
    p.seen_owner = torch::from_blob(const_cast<std::uint8_t*>(s.seen_owner.data.data()), {s.seen_owner.height, s.seen_owner.width},
                                    torch::kUInt8)
                       .clone();
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const auto& o = s.objects[i];
    const auto it = std::find(shape.class_ids.begin(), shape.class_ids.end(), o.class_id);
    if (it == shape.class_ids.end()) continue;
    const PixelBox b = boundingBox(o.mask);
    if (b.width < 2 || b.height < 2) continue;
    Target t;
    t.k = static_cast<int>(it - shape.class_ids.begin());
    t.owner = static_cast<int>(i + 1);
    t.box = {float(b.x), float(b.y), float(b.x + b.width), float(b.y + b.height)};
    t.mask = torch::from_blob(const_cast<std::uint8_t*>(o.mask.data.data()), {o.mask.height, o.mask.width}, torch::kUInt8)
                 .clone();
    p.targets.push_back(std::move(t));
  }
  return p;
}

// CenterNet's penalty-reduced focal loss over the class heatmaps.
torch::Tensor focalLoss(const torch::Tensor& logits, const torch::Tensor& target, double positives) {
  const torch::Tensor p = torch::sigmoid(logits).clamp(1e-4, 1 - 1e-4);
  const torch::Tensor pos = target.eq(1).to(torch::kFloat32);
  const torch::Tensor pos_loss = torch::log(p) * torch::pow(1 - p, 2) * pos;
  const torch::Tensor neg_loss = torch::log(1 - p) * torch::pow(p, 2) * torch::pow(1 - target, 4) * (1 - pos);
  return -(pos_loss.sum() + neg_loss.sum()) / std::max(1.0, positives);
}

}  // namespace

double trainNet(std::vector<TrainSample> samples, const TrainSettings& cfg, const std::string& model_path,
                const std::function<void(const TrainStep&)>& log) {
  if (samples.empty()) throw std::invalid_argument("trainNet: no samples");
  const bool weigh_occluded = cfg.mask_occluded_weight != 1, seen_head = cfg.shape.seen_head;
  if ((weigh_occluded || seen_head) &&
      std::any_of(samples.begin(), samples.end(), [](const TrainSample& s) { return s.seen_owner.empty(); }))
    throw std::invalid_argument("trainNet: mask_occluded_weight and a seen head need every sample's seen_owner");
  if (cfg.seen_head_only && (!seen_head || (cfg.init.empty() && !cfg.resume)))
    throw std::invalid_argument("trainNet: seen_head_only needs a shape with a seen head and a model to start from");
  torch::set_num_threads(cfg.threads > 0 ? cfg.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  torch::manual_seed(cfg.seed);
  const NetShape& shape = cfg.shape;
  net::CenterMaskNet model(shape);
  torch::optim::AdamW optimizer(cfg.seen_head_only ? model->seenHeadParameters() : model->parameters(),
                                torch::optim::AdamWOptions(cfg.learning_rate).weight_decay(cfg.weight_decay));
  int start_epoch = 0;
  double resumed_loss = 0;  // what the last epoch before a resume reported
  // The network is fully convolutional: a model of another input size starts one of this
  // size (a checkpoint to resume has this size anyway).
  auto copyWeights = [&](net::CenterMaskNet saved, const std::string& path) {
    const NetShape& o = saved->shape;
    if (o.input != shape.input || o.width != shape.width || o.class_ids != shape.class_ids)
      throw InputError(path, "shape", "differs from the model being trained (input, width or classes)");
    torch::NoGradGuard no_grad;
    // A seen head the saved model lacks starts as its full-mask head: an object's seen part
    // lies inside its full mask. Pixels it lacks keep their start, a correction of nothing.
    auto source = [](const torch::OrderedDict<std::string, torch::Tensor>& from, const std::string& key) {
      if (from.contains(key)) return from[key];
      for (const std::string fresh : net::kSeenPixelParts)
        if (key.rfind(fresh + ".", 0) == 0) return torch::Tensor();
      for (const auto& [head, twin] : {std::pair<std::string, std::string>{"seen_in.", "mask_in."}, {"seen_out.", "mask_out."}})
        if (key.rfind(head, 0) == 0) return from[twin + key.substr(head.size())];
      return from[key];  // throws, naming the key
    };
    auto copy = [&](const torch::OrderedDict<std::string, torch::Tensor>& from, torch::OrderedDict<std::string, torch::Tensor>& to) {
      for (auto& item : to)
        if (const torch::Tensor t = source(from, item.key()); t.defined()) item.value().copy_(t);
    };
    auto to = model->named_parameters(), bto = model->named_buffers();
    copy(saved->named_parameters(), to);
    copy(saved->named_buffers(), bto);
  };
  // A checkpoint is one file: the weights, the optimizer's state and the epochs done, so
  // that a run killed while writing it resumes from the one before, whole.
  if (cfg.resume && !cfg.checkpoint.empty() && std::filesystem::exists(cfg.checkpoint)) {
    torch::serialize::InputArchive checkpoint, weights, optimizer_state;
    torch::Tensor epochs_done;
    try {
      checkpoint.load_from(cfg.checkpoint);
    } catch (const std::exception&) {
      throw InputError(cfg.checkpoint, "", "not a training checkpoint (cannot be read as a libtorch archive)");
    }
    const std::string old_optim = cfg.checkpoint + ".optim", old_epoch = cfg.checkpoint + ".epoch";
    if (!checkpoint.try_read("epochs_done", epochs_done) && std::filesystem::exists(old_epoch)) {
      // A checkpoint of the three files earlier versions wrote: a model, its optimizer, the epochs.
      copyWeights(net::loadModel(cfg.checkpoint), cfg.checkpoint);
      torch::load(optimizer, old_optim);
      std::ifstream(old_epoch) >> start_epoch;
    } else {
      if (!epochs_done.defined() || epochs_done.numel() != 1 || !checkpoint.try_read("model", weights) ||
          !checkpoint.try_read("optimizer", optimizer_state))
        throw InputError(cfg.checkpoint, "", "not a training checkpoint (no model, optimizer and epochs done)");
      copyWeights(net::readModel(weights, cfg.checkpoint), cfg.checkpoint);
      optimizer.load(optimizer_state);
      start_epoch = static_cast<int>(epochs_done.item<int64_t>());
    }
    if (torch::Tensor loss; checkpoint.try_read("last_epoch_loss", loss) && loss.numel() == 1) resumed_loss = loss.item<double>();
  } else if (!cfg.init.empty()) {
    copyWeights(net::loadModel(cfg.init), cfg.init);
  }

  std::vector<Prepared> data;
  data.reserve(samples.size());
  // Each sample goes once prepared: the whole set must fit in memory only once.
  for (auto& s : samples) {
    data.push_back(prepare(s, shape));
    s = TrainSample{};
  }
  const int K = static_cast<int>(shape.class_ids.size());
  const int H = shape.input_height, W = shape.input_width, h = H / net::kStride, w = W / net::kStride;
  const int steps_per_epoch = static_cast<int>((data.size() + cfg.batch - 1) / cfg.batch);
  const int total_steps = steps_per_epoch * cfg.epochs;
  double last_epoch_loss = resumed_loss;

  for (int epoch = start_epoch; epoch < cfg.epochs; ++epoch) {
    if (cfg.seen_head_only) {  // the rest's batch-norm statistics must stay init's
      model->trainSeenHeadOnly();
    } else {
      model->train();
    }
    Rng rng(seedFor(cfg.seed, static_cast<std::uint64_t>(epoch)));
    std::vector<std::size_t> order(data.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
    double epoch_loss = 0;
    auto t0 = std::chrono::steady_clock::now();
    for (int step = 0; step < steps_per_epoch; ++step) {
      const int global = epoch * steps_per_epoch + step;
      // Linear warm-up over 100 steps (a tenth of a short run), then cosine decay to 2 %.
      const double warmup = std::min(100.0, std::max(1.0, total_steps / 10.0));
      const double lr = cfg.learning_rate * std::min(1.0, (global + 1) / warmup) *
                        (0.02 + 0.98 * 0.5 * (1 + std::cos(M_PI * global / total_steps)));
      for (auto& group : optimizer.param_groups()) static_cast<torch::optim::AdamWOptions&>(group.options()).lr(lr);

      std::vector<torch::Tensor> inputs;
      torch::Tensor heat_target = torch::zeros({0});
      std::vector<torch::Tensor> heat_targets;
      std::vector<int64_t> pos_index;       // flattened [b, k, y, x] of the centre cells
      std::vector<int64_t> box_index;       // flattened [b, y, x]
      std::vector<float> box_target;        // log(l, t, r, b)
      std::vector<float> roi;               // x0 y0 x1 y1 of jittered boxes
      std::vector<int64_t> roi_batch, roi_class;
      std::vector<torch::Tensor> roi_masks, roi_occluded, roi_seen;
      const int begin = step * cfg.batch, end = std::min<int>(begin + cfg.batch, static_cast<int>(data.size()));
      for (int b = 0; b < end - begin; ++b) {
        const Prepared& p = data[order[begin + b]];
        const bool flip_x = rng.uniform() < 0.5, flip_y = rng.uniform() < 0.5;
        torch::Tensor x = p.input;
        if (flip_x) x = x.flip({2});
        if (flip_y) x = x.flip({1});
        if (shape.input != NetInput::Depth) {  // brightness and contrast jitter on the colour planes
          const double gain = rng.uniform(0.85, 1.15), bias = rng.uniform(-0.15, 0.15);
          x = x.clone();
          x.narrow(0, 0, 3).mul_(gain).add_(bias);
        }
        inputs.push_back(x);
        torch::Tensor heat = torch::zeros({K, h, w});
        auto acc = heat.accessor<float, 3>();
        for (const Target& t : p.targets) {
          std::array<float, 4> bx = t.box;
          if (flip_x) bx = {W - t.box[2], bx[1], W - t.box[0], bx[3]};
          if (flip_y) bx = {bx[0], H - t.box[3], bx[2], H - t.box[1]};
          const float cx = (bx[0] + bx[2]) / 2, cy = (bx[1] + bx[3]) / 2;
          const int gx = std::clamp(static_cast<int>(cx / net::kStride), 0, w - 1);
          const int gy = std::clamp(static_cast<int>(cy / net::kStride), 0, h - 1);
          const float sigma = std::max(0.8f, std::sqrt((bx[2] - bx[0]) * (bx[3] - bx[1])) / net::kStride / 8);
          const int r = static_cast<int>(std::ceil(3 * sigma));
          for (int y = std::max(0, gy - r); y <= std::min(h - 1, gy + r); ++y)
            for (int xx = std::max(0, gx - r); xx <= std::min(w - 1, gx + r); ++xx) {
              const float g = std::exp(-((xx - gx) * (xx - gx) + (y - gy) * (y - gy)) / (2 * sigma * sigma));
              acc[t.k][y][xx] = std::max(acc[t.k][y][xx], g);
            }
          acc[t.k][gy][gx] = 1;
          const float ccx = (gx + 0.5f) * net::kStride, ccy = (gy + 0.5f) * net::kStride;
          pos_index.push_back(((static_cast<int64_t>(b) * K + t.k) * h + gy) * w + gx);
          box_index.push_back((static_cast<int64_t>(b) * h + gy) * w + gx);
          for (float dist : {ccx - bx[0], ccy - bx[1], bx[2] - ccx, bx[3] - ccy})
            box_target.push_back(std::log(std::max(dist, 1.f) / net::kBoxUnit));
          // Mask RoIs: the target's box, shaken a little as detections would be.
          const float jw = (bx[2] - bx[0]) * 0.05f, jh = (bx[3] - bx[1]) * 0.05f;
          roi.insert(roi.end(), {bx[0] + jw * float(rng.uniform(-1, 1)), bx[1] + jh * float(rng.uniform(-1, 1)),
                                 bx[2] + jw * float(rng.uniform(-1, 1)), bx[3] + jh * float(rng.uniform(-1, 1))});
          roi_batch.push_back(b);
          roi_class.push_back(t.k);
          torch::Tensor m = t.mask.to(torch::kFloat32);
          if (flip_x) m = m.flip({1});
          if (flip_y) m = m.flip({0});
          roi_masks.push_back(m);
          if (seen_head) {
            torch::Tensor seen = p.seen_owner.eq(t.owner).to(torch::kFloat32);
            if (flip_x) seen = seen.flip({1});
            if (flip_y) seen = seen.flip({0});
            roi_seen.push_back(seen);
          }
          if (weigh_occluded) {
            torch::Tensor occluded = (p.seen_owner.ne(0) & p.seen_owner.ne(t.owner)).to(torch::kFloat32);
            if (flip_x) occluded = occluded.flip({1});
            if (flip_y) occluded = occluded.flip({0});
            roi_occluded.push_back(occluded);
          }
        }
        heat_targets.push_back(heat);
      }
      const torch::Tensor x = torch::stack(inputs);
      const torch::Tensor target = torch::stack(heat_targets);
      std::optional<torch::NoGradGuard> frozen;  // the detector and full masks, when only the seen head learns
      if (cfg.seen_head_only) frozen.emplace();
      const auto out = model->forward(x);
      const double positives = static_cast<double>(pos_index.size());
      torch::Tensor loss_heat = cfg.seen_head_only ? torch::zeros({}) : focalLoss(out.heatmap, target, positives);
      torch::Tensor loss_box = torch::zeros({});
      torch::Tensor loss_mask = torch::zeros({});
      torch::Tensor loss_seen = torch::zeros({});
      if (!box_index.empty()) {
        const auto n = static_cast<int64_t>(box_index.size());
        const torch::Tensor rois = torch::tensor(roi).view({n, 4});
        const torch::Tensor batch_index = torch::tensor(roi_batch);
        const torch::Tensor roi_features = model->rois(out.features, rois, batch_index);
        const torch::Tensor classes = torch::tensor(roi_class).view({n, 1, 1, 1}).expand({n, 1, net::kRoi, net::kRoi});
        torch::Tensor gt, weight, seen_gt;
        {
          torch::NoGradGuard no_grad;
          const torch::Tensor grid = net::roiGrid(rois, W, H);
          auto sampled = [&](const std::vector<torch::Tensor>& masks) {
            return F::grid_sample(torch::stack(masks).unsqueeze(1), grid,
                                  F::GridSampleFuncOptions().mode(torch::kBilinear).align_corners(false))
                .gt(0.5)
                .to(torch::kFloat32);
          };
          gt = sampled(roi_masks);
          if (weigh_occluded) weight = 1 + (cfg.mask_occluded_weight - 1) * sampled(roi_occluded);
          if (seen_head) seen_gt = sampled(roi_seen);
        }
        if (!cfg.seen_head_only) {
          const torch::Tensor pred = out.boxes.permute({0, 2, 3, 1}).reshape({-1, 4}).index_select(0, torch::tensor(box_index));
          loss_box = F::smooth_l1_loss(pred, torch::tensor(box_target).view({n, 4}));
          const torch::Tensor chosen = model->fullMasks(roi_features).gather(1, classes);  // [n, 1, R, R]
          if (weigh_occluded)  // a weighted mean: the mask loss keeps its scale beside the others
            loss_mask = (F::binary_cross_entropy_with_logits(chosen, gt, F::BinaryCrossEntropyWithLogitsFuncOptions().reduction(torch::kNone)) *
                         weight).sum() / weight.sum();
          else
            loss_mask = F::binary_cross_entropy_with_logits(chosen, gt);
        }
        if (seen_head) {
          frozen.reset();
          loss_seen = F::binary_cross_entropy_with_logits(model->seenMasks(roi_features, x, rois, batch_index).gather(1, classes), seen_gt);
        }
      }
      frozen.reset();
      const torch::Tensor loss = loss_heat + loss_box + loss_mask + loss_seen;
      if (!loss.requires_grad()) continue;  // a seen head with no object in the batch
      optimizer.zero_grad();
      loss.backward();
      torch::nn::utils::clip_grad_norm_(model->parameters(), 10.0);
      optimizer.step();
      epoch_loss += loss.item<double>();
      if (log && (step % 10 == 0 || step + 1 == steps_per_epoch)) {
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        log({epoch + 1, step + 1, steps_per_epoch, loss_heat.item<double>(), loss_box.item<double>(),
             loss_mask.item<double>(), loss_seen.item<double>(), (step + 1) * cfg.batch / std::max(seconds, 1e-9)});
      }
    }
    last_epoch_loss = epoch_loss / steps_per_epoch;
    if (!cfg.checkpoint.empty()) {
      torch::serialize::OutputArchive checkpoint, weights, optimizer_state;
      net::writeModel(model, weights);
      optimizer.save(optimizer_state);
      checkpoint.write("model", weights);
      checkpoint.write("optimizer", optimizer_state);
      checkpoint.write("epochs_done", torch::tensor(static_cast<int64_t>(epoch + 1)));
      checkpoint.write("last_epoch_loss", torch::tensor(last_epoch_loss, torch::kFloat64));
      net::saveArchive(checkpoint, cfg.checkpoint);
    }
  }
  model->eval();
  net::saveModel(model, model_path);
  return last_epoch_loss;
}

}  // namespace pilepick
