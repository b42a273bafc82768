#include <gtest/gtest.h>

#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/segment/file_segmenter.h"
#include "pilepick/segment/segmenter.h"
#include "pilepick/sensor/depth_camera.h"
#include "temp_dir.h"

using namespace pilepick;

TEST(Oracle, GivesEverySeenObjectWithItsFullMask) {
  const Catalog catalog = Catalog::load(pilepick::testing::sourcePath("configs/catalog.yaml"));
  const Frame f = renderScene(loadScene(pilepick::testing::sourcePath("datasets/scenes/demo.yaml"), catalog), catalog);
  const Instances found = oracleInstances(f);
  EXPECT_EQ(found.size(), 11u);  // the tuna can under the cereal box cannot be seen
  for (const Instance& i : found) {
    EXPECT_TRUE(isSubset(i.visible, i.full));
    EXPECT_EQ(i.box, boundingBox(i.full));
  }
}

TEST(FileSegmenter, LooksPredictionsUpByImage) {
  Instance a;
  a.class_id = 3;
  FileSegmenter s({{7, {a}}});
  EXPECT_EQ(s.segment({nullptr, nullptr, 7}).size(), 1u);
  EXPECT_TRUE(s.segment({nullptr, nullptr, 8}).empty());
}
