// The seen head: a second mask branch that learns which part of each object the camera sees.
#include <gtest/gtest.h>

#include "center_mask_net.h"
#include "pilepick/core/error.h"
#include "pilepick/core/resize.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/segment/trainer.h"
#include "pilepick/sensor/depth_camera.h"
#include "mask_iou.h"
#include "temp_dir.h"

using namespace pilepick;
using pilepick::testing::maskIou;
using pilepick::testing::TempDir;

namespace {

constexpr int kW = 128, kH = 96;

const Frame& demoFrame() {
  static const Catalog catalog = Catalog::load(pilepick::testing::sourcePath("configs/catalog.yaml"));
  static const Frame f = renderScene(loadScene(pilepick::testing::sourcePath("datasets/scenes/demo.yaml"), catalog), catalog);
  return f;
}

// The demo frame at the tiny network's input, with the owner of every seen pixel.
TrainSample demoSample() {
  const Frame& f = demoFrame();
  TrainSample t;
  t.rgb = resizeRgb(f.rgb, kW, kH);
  t.depth = resizeDepth(f.depth, kW, kH);
  t.seen_owner = Image<std::uint8_t>(kW, kH, 1, 0);
  for (std::size_t i = 0; i < f.objects.size(); ++i) {
    t.objects.push_back({f.objects[i].class_id, resizeMask(f.objects[i].full, kW, kH)});
    const Mask seen = resizeMask(f.visibleMask(i), kW, kH);
    for (std::size_t p = 0; p < seen.data.size(); ++p)
      if (seen.data[p]) t.seen_owner.data[p] = static_cast<std::uint8_t>(i + 1);
  }
  return t;
}

TrainSettings tinyTraining() {
  TrainSettings s;
  s.shape.input_width = kW;
  s.shape.input_height = kH;
  s.shape.width = 8;
  for (int id = 1; id <= 13; ++id) s.shape.class_ids.push_back(id);
  s.epochs = 15;
  s.batch = 2;
  s.learning_rate = 5e-3;
  s.seed = 3;
  return s;
}

// A model of `shape` with the weights seed 0 draws, in inference mode.
net::CenterMaskNet seededModel(const NetShape& shape) {
  torch::manual_seed(0);
  net::CenterMaskNet model(shape);
  model->eval();
  return model;
}

// The model's mask logits [N, K, R, R] on the true boxes of `s`, full or seen.
torch::Tensor logitsOnTrueBoxes(net::CenterMaskNet& model, const TrainSample& s, bool seen, torch::Tensor* grid_out = nullptr) {
  torch::NoGradGuard no_grad;
  const torch::Tensor input = net::inputTensor(model->shape, &s.rgb, &s.depth);
  const auto out = model->forward(input);
  std::vector<float> boxes;
  for (const auto& o : s.objects) {
    const PixelBox b = boundingBox(o.mask);
    boxes.insert(boxes.end(), {float(b.x), float(b.y), float(b.x + b.width), float(b.y + b.height)});
  }
  const auto n = static_cast<int64_t>(s.objects.size());
  const torch::Tensor rois = torch::tensor(boxes).view({n, 4});
  if (grid_out) *grid_out = net::roiGrid(rois, kW, kH);
  const torch::Tensor batch = torch::zeros({n}, torch::kLong);
  const torch::Tensor features = model->rois(out.features, rois, batch);
  return seen ? model->seenMasks(features, input, rois, batch) : model->fullMasks(features);
}

}  // namespace

// Trained alone on a detector, the seen head leaves every output of the detector and its
// full masks bit for bit as they were, and its masks are nearer what the camera sees than
// the full masks are: it learns that the part of an object under another is not seen.
TEST(SeenHead, TrainedAloneItLearnsTheSeenPartsAndChangesNothingElse) {
  TempDir dir;
  const std::vector<TrainSample> samples(4, demoSample());
  TrainSettings s = tinyTraining();
  const std::string base = (dir.path() / "base.pt").string(), seen = (dir.path() / "seen.pt").string();
  trainNet(samples, s, base);
  s.shape.seen_head = true;
  s.seen_head_only = true;
  s.init = base;
  s.epochs = 40;  // the head alone learns on features made for full masks: slower
  std::vector<double> seen_losses;
  trainNet(samples, s, seen, [&](const TrainStep& st) {
    seen_losses.push_back(st.seen_loss);
    EXPECT_EQ(st.mask_loss, 0.0);  // only the seen head learns
  });
  ASSERT_GE(seen_losses.size(), 4u);
  EXPECT_LT(seen_losses.back(), 0.7 * seen_losses.front());

  net::CenterMaskNet a = net::loadModel(base), b = net::loadModel(seen);
  ASSERT_FALSE(a->shape.seen_head);
  ASSERT_TRUE(b->shape.seen_head);
  const TrainSample& sample = samples[0];
  const torch::Tensor x = net::inputTensor(a->shape, &sample.rgb, &sample.depth);
  torch::NoGradGuard no_grad;
  EXPECT_TRUE(torch::equal(a->forward(x).heatmap, b->forward(x).heatmap));
  EXPECT_TRUE(torch::equal(a->forward(x).boxes, b->forward(x).boxes));
  EXPECT_TRUE(torch::equal(logitsOnTrueBoxes(a, sample, false), logitsOnTrueBoxes(b, sample, false)));
  EXPECT_THROW(logitsOnTrueBoxes(a, sample, true), std::logic_error);

  // Scored on the RoI grid against the true seen part, over the objects partly hidden.
  torch::Tensor grid;
  const torch::Tensor full = logitsOnTrueBoxes(b, sample, false, &grid), seen_logits = logitsOnTrueBoxes(b, sample, true);
  const torch::Tensor owner = torch::from_blob(const_cast<std::uint8_t*>(sample.seen_owner.data.data()), {kH, kW}, torch::kUInt8);
  double full_iou = 0, seen_iou = 0;
  int partly_hidden = 0;
  for (std::size_t i = 0; i < sample.objects.size(); ++i) {
    const std::size_t shown = countPixels(sample.objects[i].mask);
    const auto visible = static_cast<std::size_t>(owner.eq(static_cast<int>(i + 1)).sum().item<int64_t>());
    if (visible < shown / 10 || visible > shown * 8 / 10) continue;
    const torch::Tensor truth = torch::nn::functional::grid_sample(
                                    owner.eq(static_cast<int>(i + 1)).to(torch::kFloat32).view({1, 1, kH, kW}), grid[static_cast<int64_t>(i)].unsqueeze(0),
                                    torch::nn::functional::GridSampleFuncOptions().align_corners(false))
                                    .gt(0.5)[0][0];
    const int k = sample.objects[i].class_id - 1;
    auto iou = [&](const torch::Tensor& logits) {
      const torch::Tensor m = logits[static_cast<int64_t>(i)][k].gt(0);
      return (m & truth).sum().item<double>() / std::max<double>(1, (m | truth).sum().item<double>());
    };
    full_iou += iou(full);
    seen_iou += iou(seen_logits);
    ++partly_hidden;
  }
  ASSERT_GE(partly_hidden, 2);
  EXPECT_GT(seen_iou / partly_hidden, full_iou / partly_hidden + 0.1)
      << partly_hidden << " objects: seen IoU " << seen_iou / partly_hidden << ", full " << full_iou / partly_hidden;

  // Through the segmenter: every instance carries a seen mask inside its full mask; with the
  // seen head off, none, and the full masks are the base model's.
  NetDecode d;
  d.score_threshold = 0.1f;
  const Instances with = NetSegmenter(seen, d).segment({&sample.rgb, &sample.depth, 0});
  ASSERT_GE(with.size(), 2u);
  std::size_t seen_pixels = 0;
  for (const Instance& inst : with) {
    ASSERT_EQ(inst.visible.width, inst.full.width);
    for (std::size_t p = 0; p < inst.visible.data.size(); ++p) {
      ASSERT_FALSE(inst.visible.data[p] && !inst.full.data[p]);
      seen_pixels += inst.visible.data[p];
    }
  }
  EXPECT_GT(seen_pixels, 0u);
  d.seen_threshold = 1;
  const Instances without = NetSegmenter(seen, d).segment({&sample.rgb, &sample.depth, 0});
  const Instances plain = NetSegmenter(base, d).segment({&sample.rgb, &sample.depth, 0});
  ASSERT_EQ(without.size(), plain.size());
  for (std::size_t k = 0; k < plain.size(); ++k) {
    EXPECT_TRUE(without[k].visible.empty());
    EXPECT_EQ(without[k].full.data, plain[k].full.data);
  }
}

// A model with a seen head reads back with it, its outputs bit for bit; training it alone
// needs a model to start from and the owners of the seen pixels.
TEST(SeenHead, SavedAndLoadedWithItsHeadAndRefusedWithoutWhatItLearns) {
  TempDir dir;
  TrainSettings s = tinyTraining();
  s.shape.seen_head = true;
  net::CenterMaskNet model = seededModel(s.shape);
  const std::string path = (dir.path() / "m.pt").string();
  net::saveModel(model, path);
  net::CenterMaskNet back = net::loadModel(path);
  ASSERT_TRUE(back->shape.seen_head);
  const TrainSample sample = demoSample();
  EXPECT_TRUE(torch::equal(logitsOnTrueBoxes(model, sample, true), logitsOnTrueBoxes(back, sample, true)));

  s.epochs = 1;
  s.seen_head_only = true;
  EXPECT_THROW(trainNet({sample}, s, (dir.path() / "x.pt").string()), std::invalid_argument);  // no init
  s.init = path;
  TrainSample no_owners = sample;
  no_owners.seen_owner = Image<std::uint8_t>();
  EXPECT_THROW(trainNet({no_owners}, s, (dir.path() / "x.pt").string()), std::invalid_argument);
  EXPECT_NO_THROW(trainNet({sample}, s, (dir.path() / "x.pt").string()));
}

// The seen head's pixels start as a correction of nothing, so that a head trained without
// them goes on from where it was; trained on, they fit the seen parts closer than the same
// training without them, and the model reads back with them, through the segmenter too.
TEST(SeenHead, ItsPixelsStartAtNothingAndFitTheSeenPartsCloser) {
  TempDir dir;
  TrainSettings s = tinyTraining();
  s.shape.seen_head = true;
  net::CenterMaskNet plain = seededModel(s.shape);
  s.shape.seen_pixels = true;
  net::CenterMaskNet pixels = seededModel(s.shape);  // the same weights, the pixels' parts registered last
  const TrainSample sample = demoSample();
  EXPECT_TRUE(torch::equal(logitsOnTrueBoxes(plain, sample, true), logitsOnTrueBoxes(pixels, sample, true)));

  const std::vector<TrainSample> samples(4, sample);
  s = tinyTraining();
  const std::string base = (dir.path() / "base.pt").string(), seen = (dir.path() / "seen.pt").string();
  trainNet(samples, s, base);
  s.shape.seen_head = true;
  s.seen_head_only = true;
  s.init = base;
  s.epochs = 20;
  trainNet(samples, s, seen);
  // From the same head, on the same batches: without pixels, and with them.
  s.init = seen;
  s.epochs = 20;
  struct Run {
    double first = 0, last_epoch = 0;
  };
  auto onFrom = [&](bool with_pixels, const std::string& out) {
    s.shape.seen_pixels = with_pixels;
    Run r;
    bool logged = false;
    r.last_epoch = trainNet(samples, s, out, [&](const TrainStep& st) {
      if (!logged) r.first = st.seen_loss;
      logged = true;
    });
    return r;
  };
  const std::string px_path = (dir.path() / "px.pt").string();
  const Run without = onFrom(false, (dir.path() / "more.pt").string()), with = onFrom(true, px_path);
  EXPECT_NEAR(with.first, without.first, 1e-6);  // the first step is scored before it learns
  EXPECT_LT(with.last_epoch, 0.8 * without.last_epoch) << "seen loss with pixels " << with.last_epoch << ", without " << without.last_epoch;

  net::CenterMaskNet trained = net::loadModel(px_path);
  ASSERT_TRUE(trained->shape.seen_pixels);
  const std::string again = (dir.path() / "again.pt").string();
  net::saveModel(trained, again);
  net::CenterMaskNet back = net::loadModel(again);
  EXPECT_TRUE(torch::equal(logitsOnTrueBoxes(trained, sample, true), logitsOnTrueBoxes(back, sample, true)));
  NetDecode d;
  d.score_threshold = 0.1f;
  const Instances found = NetSegmenter(px_path, d).segment({&sample.rgb, &sample.depth, 0});
  ASSERT_GE(found.size(), 2u);
  std::size_t seen_pixels = 0;
  for (const Instance& inst : found) seen_pixels += countPixels(inst.visible);
  EXPECT_GT(seen_pixels, 0u);
}
