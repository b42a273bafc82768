#include <algorithm>

#include <gtest/gtest.h>

#include "center_mask_net.h"
#include "pilepick/core/error.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/segment/net_segmenter.h"
#include "pilepick/sensor/depth_camera.h"
#include "fixture_model.h"
#include "mask_iou.h"
#include "temp_dir.h"

using namespace pilepick;
using pilepick::testing::fixtureModel;
using pilepick::testing::maskIou;
using pilepick::testing::TempDir;

namespace {

Frame demoFrame() {
  const Catalog catalog = Catalog::load(pilepick::testing::sourcePath("configs/catalog.yaml"));
  return renderScene(loadScene(pilepick::testing::sourcePath("datasets/scenes/demo.yaml"), catalog), catalog);
}

// How an ensemble of one trained model at two scales behaves is a property of a model that
// finds objects surely: the committed seen-head model kPerceptionModel was tuned from.
std::string sureModel() { return pilepick::testing::sourcePath("datasets/models/pick-seen-px.pt"); }

// A model's weights behind another input size: the network is fully convolutional, so this
// is a model that sees the same image at another scale.
std::string modelAt(const std::string& model, const TempDir& dir, int width, int height) {
  net::CenterMaskNet m = net::loadModel(model);
  m->shape.input_width = width;
  m->shape.input_height = height;
  const std::string path = (dir.path() / ("model-" + std::to_string(width) + ".pt")).string();
  net::saveModel(m, path);
  return path;
}

// The best IoU of `i` with an instance of its class in `v`.
double bestMatch(const Instance& i, const Instances& v) {
  double best = 0;
  for (const Instance& o : v)
    if (o.class_id == i.class_id) best = std::max(best, maskIou(i.full, o.full));
  return best;
}

}  // namespace

// Averaging a model with itself changes nothing: the same instances, bit for bit.
TEST(NetEnsemble, AModelTwiceIsThatModel) {
  const Frame f = demoFrame();
  const Instances one = NetSegmenter(fixtureModel()).segment({&f.rgb, &f.depth, 0});
  const Instances two = NetSegmenter(fixtureModel() + "," + fixtureModel()).segment({&f.rgb, &f.depth, 0});
  ASSERT_GE(one.size(), 4u);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    EXPECT_EQ(one[k].class_id, two[k].class_id);
    EXPECT_EQ(one[k].score, two[k].score);
    EXPECT_EQ(one[k].full.data, two[k].full.data);
  }
}

// Models of different input sizes meet on the first one's grid, with their box distances in
// its pixels, so the order of the models hardly matters: the two orders find the same
// objects with the same masks, but for the grids' sampling near the score threshold. Box
// distances left at the other model's scale would make one order's masks 1.5 times the
// other's.
TEST(NetEnsemble, ModelsOfDifferentInputSizesAgreeWhicheverComesFirst) {
  TempDir dir;
  const Frame f = demoFrame();
  const std::string small = sureModel(), large = modelAt(small, dir, 480, 360);
  const Instances ab = NetSegmenter(small + "," + large).segment({&f.rgb, &f.depth, 0});
  const Instances ba = NetSegmenter(large + "," + small).segment({&f.rgb, &f.depth, 0});
  const Instances alone = NetSegmenter(large).segment({&f.rgb, &f.depth, 0});
  int clear = 0;
  for (const Instance& i : ab) {
    EXPECT_EQ(i.full.width, f.rgb.width);
    if (i.score < 0.35f) continue;
    ++clear;
    EXPECT_GT(bestMatch(i, ba), 0.9) << "score " << i.score;
  }
  EXPECT_GE(clear, 4);
  // And the ensemble is not one of its models: the rescaled one alone masks differently.
  double mean_alone = 0;
  for (const Instance& i : ab) mean_alone += bestMatch(i, alone) / ab.size();
  EXPECT_LT(mean_alone, 0.8);
}

TEST(NetEnsemble, ModelsThatDisagreeOnInputOrClassesAreBadInput) {
  TempDir dir;
  const std::string square = modelAt(fixtureModel(), dir, 160, 160);
  NetShape fewer_classes = net::loadModel(fixtureModel())->shape;
  fewer_classes.class_ids.pop_back();
  net::CenterMaskNet fewer(fewer_classes);
  const std::string fewer_path = (dir.path() / "fewer.pt").string();
  net::saveModel(fewer, fewer_path);
  for (const std::string& other : {square, fewer_path, (dir.path() / "missing.pt").string()}) {
    try {
      NetSegmenter net(fixtureModel() + "," + other);
      FAIL() << other;
    } catch (const InputError& e) {
      // Either the ensemble or the file that is no model is named.
      EXPECT_NE(std::string(e.what()).find(other == square || other == fewer_path ? "ensemble" : "missing.pt"), std::string::npos)
          << e.what();
    }
  }
}
