// Training configs (configs/train/*.yaml): what they read, what they take when a key is
// absent, and bad values refused with one line naming the field.
#include <gtest/gtest.h>

#include "load_error.h"
#include "pilepick/config/train_config.h"

using namespace pilepick;
using pilepick::testing::sourcePath;
using pilepick::testing::TempDir;

namespace {

std::string errorOf(const std::string& text) { return pilepick::testing::loadError("t.yaml", text, loadTrainConfig); }

const std::string kMinimal = "name: x\ndataset: d.json\nmodel: m.pt\n";

}  // namespace

TEST(TrainConfig, TheSmokeConfigIsRead) {
  const TrainConfig c = loadTrainConfig(sourcePath("configs/train/smoke.yaml"));
  EXPECT_EQ(c.name, "smoke");
  ASSERT_EQ(c.datasets.size(), 1u);
  EXPECT_EQ(c.datasets[0], "data/smoke/coco_train.json");
  EXPECT_EQ(c.input_width, 160);
  EXPECT_EQ(c.input_height, 128);
  EXPECT_EQ(c.width, 8);
  EXPECT_EQ(c.epochs, 2);
  EXPECT_EQ(c.model, "data/smoke-model.pt");
  EXPECT_EQ(c.checkpoint, "data/smoke-model.pt.ckpt");  // beside the model unless named
}

TEST(TrainConfig, AListOfDatasetsIsTrainedOnTogether) {
  TempDir dir;
  const TrainConfig c = loadTrainConfig(dir.write("t.yaml", "name: x\ndataset: [a.json, b.json]\nmodel: m.pt\n"));
  EXPECT_EQ(c.datasets, (std::vector<std::string>{"a.json", "b.json"}));
}

TEST(TrainConfig, BadValuesNameTheField) {
  EXPECT_EQ(errorOf(kMinimal + "annotation: modal\n"), "t.yaml: annotation: must be full or visible");
  EXPECT_EQ(errorOf(kMinimal + "input_size: [100, 128]\n").substr(0, 32), "t.yaml: input_size: must be [wid");
  EXPECT_EQ(errorOf(kMinimal + "epochs: 0\n"), "t.yaml: epochs: must be in 1..10000");
  EXPECT_EQ(errorOf(kMinimal + "learning_rate: 0\n"), "t.yaml: learning_rate: must be in (0, 1]");
  EXPECT_EQ(errorOf(kMinimal + "seen_pixels: true\n"), "t.yaml: seen_pixels: needs seen_head: true");
  EXPECT_EQ(errorOf(kMinimal + "epoch: 3\n"), "t.yaml: epoch: unknown key");
  EXPECT_EQ(errorOf("name: x\ndataset: []\nmodel: m.pt\n"), "t.yaml: dataset: must name at least one COCO-amodal file");
  EXPECT_EQ(errorOf("name: x\ndataset: d.json\n"), "t.yaml: model: missing");
  EXPECT_EQ(errorOf(kMinimal), "no error");
}
