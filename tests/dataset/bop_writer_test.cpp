// The COCO-amodal annotations of a written scene: ignored objects are crowd regions, so
// COCO's own evaluator leaves them out as pilepick's does.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pilepick/dataset/annotation.h"
#include "pilepick/dataset/bop_writer.h"
#include "pilepick/dataset/coco_amodal_reader.h"
#include "temp_dir.h"

using namespace pilepick;
using pilepick::testing::TempDir;
using nlohmann::json;

namespace {

// A 100 x 100 view of three squares: 0 in full view (400 px, 4 % of the image), 1 hidden
// under it, 2 showing 50 px (0.5 %, under the 0.75 % of the thesis).
AnnotatedView threeSquares() {
  Frame f;
  f.camera.width = f.camera.height = 100;
  f.camera.fx = f.camera.fy = 100;
  f.camera.cx = f.camera.cy = 50;
  f.depth = Image<float>(100, 100, 1, 0.6f);
  f.rgb = Image<std::uint8_t>(100, 100, 3, 128);
  f.visible = Image<std::uint16_t>(100, 100, 1, 0);
  auto square = [](int x0, int y0, int w, int h) {
    Mask m(100, 100, 1, 0);
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x) m.at(x, y) = 1;
    return m;
  };
  f.objects = {{"box", 1, square(10, 10, 20, 20)}, {"can", 2, square(15, 15, 10, 10)}, {"cup", 3, square(60, 60, 10, 10)}};
  for (int y = 10; y < 30; ++y)
    for (int x = 10; x < 30; ++x) f.visible.at(x, y) = 1;
  for (int y = 60; y < 65; ++y)
    for (int x = 60; x < 70; ++x) f.visible.at(x, y) = 3;
  std::vector<SceneObject> objects(3);
  for (std::size_t k = 0; k < 3; ++k) {
    objects[k].class_name = f.objects[k].class_name;
    objects[k].class_id = f.objects[k].class_id;
  }
  AnnotatedView v;
  v.objects = annotate(f, objects, 0.0075);
  v.frame = std::move(f);
  return v;
}

}  // namespace

TEST(BopWriter, IgnoredAnnotationsAreCrowdRegionsAndReadBackIgnored) {
  const TempDir dir;
  const std::string fragment = writeBopScene(dir.path() / "train" / "000000", "train/000000", 0, {threeSquares()}, 1);
  const json coco = json::parse(fragment);
  ASSERT_EQ(coco["annotations"].size(), 3u);
  const json& seen = coco["annotations"][0];
  const json& hidden = coco["annotations"][1];
  const json& sliver = coco["annotations"][2];
  EXPECT_EQ(seen["visible_area"], 400);
  EXPECT_EQ(seen["iscrowd"], 0);
  EXPECT_EQ(seen["ignore"], 0);
  EXPECT_EQ(hidden["visible_area"], 0);
  EXPECT_EQ(hidden["iscrowd"], 1);
  EXPECT_EQ(hidden["ignore"], 1);
  EXPECT_EQ(sliver["visible_area"], 50);
  EXPECT_EQ(sliver["iscrowd"], 1);
  EXPECT_EQ(sliver["ignore"], 1);

  // pilepick's own reader ignores the same objects.
  const std::vector<GtImage> back = readCocoAmodal(dir.write("coco.json", fragment));
  ASSERT_EQ(back.size(), 1u);
  ASSERT_EQ(back[0].objects.size(), 3u);
  EXPECT_FALSE(back[0].objects[0].ignore);
  EXPECT_TRUE(back[0].objects[1].ignore);
  EXPECT_TRUE(back[0].objects[2].ignore);
}
