#include <algorithm>

#include <gtest/gtest.h>

#include "center_mask_net.h"
#include "pilepick/core/error.h"
#include "pilepick/core/resize.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/segment/trainer.h"
#include "pilepick/sensor/depth_camera.h"
#include "fixture_model.h"
#include "mask_iou.h"
#include "temp_dir.h"

using namespace pilepick;
using pilepick::testing::fixtureModel;
using pilepick::testing::maskIou;
using pilepick::testing::TempDir;

namespace {

NetShape tinyShape() {
  NetShape s;
  s.input_width = 128;
  s.input_height = 96;
  s.width = 8;
  for (int id = 1; id <= 13; ++id) s.class_ids.push_back(id);
  return s;
}

const Catalog& demoCatalog() {
  static const Catalog c = Catalog::load(pilepick::testing::sourcePath("configs/catalog.yaml"));
  return c;
}

// The demo scene, rendered once for every test that looks at it.
const Frame& demoFrame() {
  static const Frame f = renderScene(loadScene(pilepick::testing::sourcePath("datasets/scenes/demo.yaml"), demoCatalog()), demoCatalog());
  return f;
}

// Detections from 0.6, a wanted class's from 0.2: far enough apart that some class of the
// demo scene shows only when wanted.
NetDecode wantedFarBelow() {
  NetDecode d;
  d.score_threshold = 0.6f;
  d.wanted_score = 0.2f;
  return d;
}

// The demo scene rendered and shrunk to the tiny network's input (or another size).
TrainSample demoSample(int width = 128, int height = 96) { return pilepick::testing::demoTrainSample(demoFrame(), width, height); }

// Fifteen epochs of the tiny network on four copies of the demo frame.
TrainSettings tinyTraining() {
  TrainSettings s;
  s.shape = tinyShape();
  s.epochs = 15;
  s.batch = 2;
  s.learning_rate = 5e-3;
  s.seed = 3;
  return s;
}

}  // namespace

TEST(Net, FewTrainingStepsLowerTheLoss) {
  TempDir dir;
  const TrainSettings s = tinyTraining();
  const std::vector<TrainSample> samples(4, demoSample());
  std::vector<double> losses;
  trainNet(samples, s, (dir.path() / "m.pt").string(), [&](const TrainStep& st) {
    losses.push_back(st.heatmap_loss + st.box_loss + st.mask_loss);
  });
  ASSERT_GE(losses.size(), 12u);
  const double first = (losses[0] + losses[1]) / 2, last = (losses[losses.size() - 1] + losses[losses.size() - 2]) / 2;
  EXPECT_LT(last, 0.6 * first) << first << " -> " << last;
}

// Fine-tuning starts from the given model's weights: its first steps already have the low
// loss the model reached, where random weights start high. A model of another shape is
// bad input.
TEST(Net, TrainingFromAModelStartsWhereItLeftOff) {
  TempDir dir;
  TrainSettings s = tinyTraining();
  const std::vector<TrainSample> samples(4, demoSample());
  const std::string trained = (dir.path() / "trained.pt").string();
  std::vector<double> scratch;
  trainNet(samples, s, trained, [&](const TrainStep& st) { scratch.push_back(st.heatmap_loss + st.box_loss + st.mask_loss); });
  ASSERT_GE(scratch.size(), 4u);

  s.epochs = 1;
  s.init = trained;
  std::vector<double> tuned;
  trainNet(samples, s, (dir.path() / "tuned.pt").string(),
           [&](const TrainStep& st) { tuned.push_back(st.heatmap_loss + st.box_loss + st.mask_loss); });
  ASSERT_FALSE(tuned.empty());
  EXPECT_LT(tuned.front(), 0.6 * scratch.front()) << scratch.front() << " from scratch vs " << tuned.front();

  // The network is fully convolutional: a model of another input size starts a finer one.
  TrainSettings finer = s;
  finer.shape.input_width += 32;
  finer.shape.input_height += 32;
  std::vector<double> at_finer;
  trainNet(std::vector<TrainSample>(4, demoSample(finer.shape.input_width, finer.shape.input_height)), finer,
           (dir.path() / "finer.pt").string(),
           [&](const TrainStep& st) { at_finer.push_back(st.heatmap_loss + st.box_loss + st.mask_loss); });
  ASSERT_FALSE(at_finer.empty());
  EXPECT_LT(at_finer.front(), 0.8 * scratch.front()) << scratch.front() << " from scratch vs " << at_finer.front();

  s.shape.width = 16;
  EXPECT_THROW(trainNet(samples, s, (dir.path() / "wide.pt").string()), InputError);
}

namespace {

// The demo sample with which object is seen at each pixel, as weighing the occluded pixels needs.
TrainSample demoSampleWithOwners() {
  const Frame& f = demoFrame();
  TrainSample t = demoSample();
  t.seen_owner = Image<std::uint8_t>(128, 96, 1, 0);
  for (std::size_t i = 0; i < f.objects.size(); ++i) {
    const Mask seen = resizeMask(f.visibleMask(i), 128, 96);
    for (std::size_t p = 0; p < seen.data.size(); ++p)
      if (seen.data[p]) t.seen_owner.data[p] = static_cast<std::uint8_t>(i + 1);
  }
  return t;
}

// The model's mean mask loss over the pixels of the true boxes where another object is seen
// (hidden parts and occluders), against the true full masks.
double occludedMaskLoss(const std::string& model_path, const TrainSample& s) {
  torch::NoGradGuard no_grad;
  net::CenterMaskNet model = net::loadModel(model_path);
  model->eval();
  const auto out = model->forward(net::inputTensor(model->shape, &s.rgb, &s.depth));
  std::vector<float> boxes;
  std::vector<int64_t> classes;
  std::vector<torch::Tensor> full, occluded;
  const torch::Tensor owner = torch::from_blob(const_cast<std::uint8_t*>(s.seen_owner.data.data()), {96, 128}, torch::kUInt8);
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const PixelBox b = boundingBox(s.objects[i].mask);
    if (b.width < 2 || b.height < 2) continue;
    boxes.insert(boxes.end(), {float(b.x), float(b.y), float(b.x + b.width), float(b.y + b.height)});
    classes.push_back(s.objects[i].class_id - 1);
    full.push_back(torch::from_blob(const_cast<std::uint8_t*>(s.objects[i].mask.data.data()), {96, 128}, torch::kUInt8)
                       .to(torch::kFloat32));
    occluded.push_back((owner.ne(0) & owner.ne(static_cast<int>(i + 1))).to(torch::kFloat32));
  }
  const auto n = static_cast<int64_t>(classes.size());
  const torch::Tensor rois = torch::tensor(boxes).view({n, 4});
  const torch::Tensor logits = model->masks(out.features, rois, torch::zeros({n}, torch::kLong))
                                   .gather(1, torch::tensor(classes).view({n, 1, 1, 1}).expand({n, 1, net::kRoi, net::kRoi}));
  const torch::Tensor grid = net::roiGrid(rois, 128, 96);
  auto sampled = [&](const std::vector<torch::Tensor>& m) {
    return torch::nn::functional::grid_sample(torch::stack(m).unsqueeze(1), grid,
                                              torch::nn::functional::GridSampleFuncOptions().align_corners(false))
        .gt(0.5)
        .to(torch::kFloat32);
  };
  const torch::Tensor where = sampled(occluded);
  const torch::Tensor loss = torch::nn::functional::binary_cross_entropy_with_logits(
      logits, sampled(full), torch::nn::functional::BinaryCrossEntropyWithLogitsFuncOptions().reduction(torch::kNone));
  return ((loss * where).sum() / where.sum().clamp_min(1)).item<double>();
}

}  // namespace

// Weighing the mask loss where another object is seen trains the part of a full mask that
// must be inferred: after the same training, the loss there is lower than without the weight.
// A sample without its owners is refused rather than trained on unweighted.
TEST(Net, WeighingOccludedPixelsTrainsTheHiddenPartsHarder) {
  TempDir dir;
  const std::vector<TrainSample> samples(4, demoSampleWithOwners());
  TrainSettings s = tinyTraining();
  s.epochs = 30;  // the hidden parts are a small share of the demo's pixels: their loss settles late
  const std::string plain = (dir.path() / "plain.pt").string(), weighed = (dir.path() / "weighed.pt").string();
  trainNet(samples, s, plain);
  s.mask_occluded_weight = 4;
  trainNet(samples, s, weighed);
  const double a = occludedMaskLoss(plain, samples[0]), b = occludedMaskLoss(weighed, samples[0]);
  EXPECT_LT(b, 0.88 * a) << "occluded mask loss " << a << " unweighted, " << b << " weighed";

  EXPECT_THROW(trainNet(std::vector<TrainSample>(2, demoSample()), s, (dir.path() / "x.pt").string()), std::invalid_argument);
}

TEST(Net, SaveThenLoadGivesIdenticalOutputs) {
  TempDir dir;
  torch::manual_seed(0);
  net::CenterMaskNet model(tinyShape());
  model->eval();
  const TrainSample s = demoSample();
  const torch::Tensor x = net::inputTensor(model->shape, &s.rgb, &s.depth);
  const auto a = model->forward(x);
  const std::string path = (dir.path() / "m.pt").string();
  net::saveModel(model, path);
  net::CenterMaskNet back = net::loadModel(path);
  const auto b = back->forward(x);
  EXPECT_TRUE(torch::equal(a.heatmap, b.heatmap));
  EXPECT_TRUE(torch::equal(a.boxes, b.boxes));
  EXPECT_EQ(back->shape.class_ids, model->shape.class_ids);
  // And through the public segmenter: the same file twice gives the same instances, even
  // when something else in the process has set libtorch's thread count meanwhile.
  NetDecode d;
  d.score_threshold = 0.0f;
  d.max_instances = 5;
  NetSegmenter one(path, d), two(path, d);
  const Instances i1 = one.segment({&s.rgb, &s.depth, 0});
  torch::set_num_threads(1);
  const Instances i2 = two.segment({&s.rgb, &s.depth, 0});
  ASSERT_EQ(i1.size(), i2.size());
  for (std::size_t k = 0; k < i1.size(); ++k) {
    EXPECT_EQ(i1[k].full.data, i2[k].full.data);
    EXPECT_EQ(i1[k].score, i2[k].score);
  }
}

TEST(Net, AModelFileOfTheWrongKindIsBadInput) {
  TempDir dir;
  EXPECT_THROW(NetSegmenter(dir.write("x.pt", "not a model")), InputError);
  EXPECT_THROW(NetSegmenter((dir.path() / "missing.pt").string()), InputError);
  // A valid libtorch archive that is not a pilepick model.
  torch::serialize::OutputArchive a;
  a.write("something", torch::ones({2}));
  a.save_to((dir.path() / "other.pt").string());
  try {
    NetSegmenter((dir.path() / "other.pt").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pilepick_meta: not a pilepick segmenter model"), std::string::npos);
  }
}

namespace {

template <typename T>
Image<T> mirrored(const Image<T>& in) {
  Image<T> out(in.width, in.height, in.channels);
  for (int v = 0; v < in.height; ++v)
    for (int u = 0; u < in.width; ++u)
      for (int c = 0; c < in.channels; ++c) out.at(in.width - 1 - u, v, c) = in.at(u, v, c);
  return out;
}

}  // namespace

// Averaging the image with its mirror image makes the segmenter exactly mirror-symmetric:
// the mirrored frame gives the mirrored instances with the same scores. A wrong flip axis or
// unswapped left/right box distances breaks the symmetry.
TEST(Net, MirrorAverageIsMirrorSymmetric) {
  const Frame& f = demoFrame();
  for (const int views : {2, 4}) {
    NetDecode d;
    d.score_threshold = 0.1f;
    d.views = views;
    NetSegmenter net(fixtureModel(), d);
    // At the network's input size, so that no resampling breaks the symmetry.
    const Image<std::uint8_t> rgb = resizeRgb(f.rgb, net.shape().input_width, net.shape().input_height), rgb_m = mirrored(rgb);
    const Image<float> depth = resizeDepth(f.depth, net.shape().input_width, net.shape().input_height), depth_m = mirrored(depth);
    const Instances a = net.segment({&rgb, &depth, 0}), b = net.segment({&rgb_m, &depth_m, 0});
    ASSERT_GE(a.size(), 4u) << views;
    ASSERT_EQ(a.size(), b.size()) << views;
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].class_id, b[k].class_id) << views << " views, instance " << k;
      EXPECT_NEAR(a[k].score, b[k].score, 1e-5) << views << " views, instance " << k;
      EXPECT_GT(maskIou(mirrored(a[k].full), b[k].full), 0.99) << views << " views, instance " << k;
    }
  }
  NetDecode three;
  three.views = 3;
  EXPECT_THROW(NetSegmenter(fixtureModel(), three), std::invalid_argument);
}

// A mask cut low carries its sure part: inside it, and to the pixel the mask that a cut at
// the sure threshold gives. Cut at the sure threshold itself, the whole mask is sure.
TEST(Net, AMaskCutLowCarriesTheSurePartCutAtTheSureThreshold) {
  const Frame& f = demoFrame();
  // Repeats kept: masks cut lower overlap more, and the two cuts are to hold the same detections.
  NetDecode plain_decode;
  plain_decode.mask_nms_iou = 1;
  NetDecode low = plain_decode;
  low.mask_threshold = 0.05f;
  const Instances a = NetSegmenter(fixtureModel(), low).segment({&f.rgb, &f.depth, 0});
  const Instances plain = NetSegmenter(fixtureModel(), plain_decode).segment({&f.rgb, &f.depth, 0});
  ASSERT_GE(a.size(), 4u);
  ASSERT_EQ(a.size(), plain.size());
  std::size_t full = 0, sure = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].sure.width, a[k].full.width);
    ASSERT_EQ(a[k].sure.height, a[k].full.height);
    std::size_t outside = 0;
    for (std::size_t p = 0; p < a[k].full.pixels(); ++p) outside += a[k].sure.data[p] && !a[k].full.data[p];
    EXPECT_EQ(outside, 0u) << "instance " << k;
    EXPECT_EQ(a[k].sure.data, plain[k].full.data) << "instance " << k;
    EXPECT_TRUE(plain[k].sure.empty()) << "instance " << k;
    full += countPixels(a[k].full);
    sure += countPixels(a[k].sure);
  }
  EXPECT_LT(sure, full);  // the low cut reaches further
}

// A wanted class is kept down to its own lower score, and nothing else changes: the same
// detections with the same scores and masks, and only the wanted class's fainter ones more.
TEST(Net, AWantedClassIsKeptDownToItsOwnScoreAndNothingElseChanges) {
  const Frame& f = demoFrame();
  const NetDecode d = wantedFarBelow();
  NetSegmenter net(fixtureModel(), d);
  const Instances strong = net.segment({&f.rgb, &f.depth, 0});
  // A class the strong detections lack but a 0.2 threshold finds.
  NetDecode all = d;
  all.score_threshold = 0.2f;
  const Instances faint = NetSegmenter(fixtureModel(), all).segment({&f.rgb, &f.depth, 0});
  auto has = [](const Instances& v, int c) { return std::any_of(v.begin(), v.end(), [&](const Instance& i) { return i.class_id == c; }); };
  int wanted = 0;
  for (const Instance& i : faint)
    if (!has(strong, i.class_id)) wanted = i.class_id;
  ASSERT_GT(wanted, 0) << "the demo scene should have a class seen only faintly";

  SegmentInput in{&f.rgb, &f.depth, 0};
  in.wanted_class = wanted;
  const Instances looked = net.segment(in);
  std::size_t k = 0, added = 0;
  for (const Instance& i : looked) {
    if (i.score < d.score_threshold) {
      EXPECT_EQ(i.class_id, wanted);
      EXPECT_GE(i.score, d.wanted_score);
      ++added;
      continue;
    }
    ASSERT_LT(k, strong.size());
    EXPECT_EQ(i.class_id, strong[k].class_id);
    EXPECT_EQ(i.score, strong[k].score);
    EXPECT_EQ(i.full.data, strong[k].full.data);
    ++k;
  }
  EXPECT_EQ(k, strong.size());
  EXPECT_GE(added, 1u);
}

// A second look decodes the first pass again: the same instances, to the last pixel, as
// running the network once more for the wanted class.
TEST(Net, DecodingOnePassAgainGivesWhatASecondRunGives) {
  const Frame& f = demoFrame();
  NetDecode d = wantedFarBelow();
  d.wanted_first_below = 0.7f;
  NetSegmenter net(fixtureModel(), d);
  const auto pass = net.forward({&f.rgb, &f.depth, 0});
  std::vector<int> wanted = {0};
  for (const ObjectClass& c : demoCatalog().classes()) wanted.push_back(c.id);
  const std::size_t plain = net.decode(*pass, 0).size();
  int more = 0;  // classes whose fainter detections join: the wanted decoding is exercised
  for (const int id : wanted) {
    const Instances run = net.segment({&f.rgb, &f.depth, 0, id});
    const Instances decoded = net.decode(*pass, id);
    ASSERT_EQ(decoded.size(), run.size()) << "class " << id;
    for (std::size_t k = 0; k < run.size(); ++k) {
      EXPECT_EQ(decoded[k].class_id, run[k].class_id);
      EXPECT_EQ(decoded[k].score, run[k].score);
      EXPECT_EQ(decoded[k].full.data, run[k].full.data);
      EXPECT_EQ(decoded[k].sure.data, run[k].sure.data);
    }
    more += decoded.size() > plain;
  }
  EXPECT_GE(more, 1);
}

// The look on a target decodes the pass once more for the faint detections inside a region
// alone: what decoding every class down to that score adds there, the same classes and
// scores in the same order, and masks only for those.
TEST(Net, FaintDetectionsInARegionAreWhatALowerThresholdAddsThere) {
  const Frame& f = demoFrame();
  const NetDecode d = wantedFarBelow();
  NetSegmenter net(fixtureModel(), d);
  NetDecode low = d;
  low.score_threshold = 0.2f;
  const Instances all = NetSegmenter(fixtureModel(), low).segment({&f.rgb, &f.depth, 0});
  const auto pass = net.forward({&f.rgb, &f.depth, 0});
  const Instances decoded = net.decode(*pass, 0);
  ASSERT_FALSE(decoded.empty());

  const PixelBox image{0, 0, f.rgb.width, f.rgb.height};
  const Instances faint = net.fainter(*pass, decoded, 0.2f, image);
  Instances added;
  for (const Instance& i : all)
    if (i.score < d.score_threshold) added.push_back(i);
  ASSERT_GE(added.size(), 1u) << "the demo scene should have faint detections";
  ASSERT_EQ(faint.size(), added.size());
  for (std::size_t k = 0; k < faint.size(); ++k) {
    EXPECT_EQ(faint[k].class_id, added[k].class_id);
    EXPECT_EQ(faint[k].score, added[k].score);
    EXPECT_GT(maskIou(faint[k].full, added[k].full), 0.99);
  }

  // Inside one object's box: some of them, each meeting the box; an empty region: none.
  const PixelBox box = decoded.front().box;
  const Instances near = net.fainter(*pass, decoded, 0.2f, box);
  EXPECT_LE(near.size(), faint.size());
  for (const Instance& i : near) {
    EXPECT_LT(i.box.x, box.x + box.width);
    EXPECT_GT(i.box.x + i.box.width, box.x);
    EXPECT_LT(i.box.y, box.y + box.height);
    EXPECT_GT(i.box.y + i.box.height, box.y);
  }
  EXPECT_TRUE(net.fainter(*pass, decoded, 0.2f, PixelBox{0, 0, 0, 0}).empty());
}
