#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pilepick/core/error.h"
#include "pilepick/dataset/dataset_stats.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/viz/png.h"
#include "temp_dir.h"

using namespace pilepick;
using pilepick::testing::TempDir;
using nlohmann::json;

namespace {

// Three 100 x 100 images (10 000 px each), five objects with known areas:
//   a: 1000 / 1000 visible        -> non-occluded
//   b:  500 /  100                -> occluded
//   c: 2000 /    0                -> occluded, fully hidden, bad (below 75 px)
//   d:  400 /  390 (97.5 %)       -> non-occluded
//   e:  300 /   50                -> occluded, bad
std::string threeImageCoco() {
  json images = json::array();
  for (int i = 1; i <= 3; ++i) images.push_back({{"id", i}, {"width", 100}, {"height", 100}});
  auto ann = [](int id, int image, int cat, int area, int visible) {
    return json{{"id", id}, {"image_id", image}, {"category_id", cat}, {"area", area}, {"visible_area", visible}};
  };
  return json{{"images", images},
              {"categories", {{{"id", 1}, {"name", "can"}}, {{"id", 2}, {"name", "box"}}}},
              {"annotations", {ann(1, 1, 1, 1000, 1000), ann(2, 1, 2, 500, 100), ann(3, 2, 1, 2000, 0),
                               ann(4, 2, 2, 400, 390), ann(5, 3, 2, 300, 50)}}}
      .dump();
}

}  // namespace

TEST(DatasetStats, HandBuiltDatasetGivesKnownNumbers) {
  TempDir dir;
  std::uint64_t images = 0;
  const auto objects = readCocoAmodalObjects(dir.write("coco.json", threeImageCoco()), &images);
  const DatasetStats s = computeStats(objects, images);
  EXPECT_EQ(s.images, 3u);
  EXPECT_EQ(s.objects, 5u);
  EXPECT_EQ(s.non_occluded, 2u);
  EXPECT_EQ(s.occluded, 3u);
  EXPECT_EQ(s.hidden, 1u);
  EXPECT_EQ(s.bad_masks, 2u);
  EXPECT_EQ(s.class_count.at("can"), 2u);
  EXPECT_EQ(s.class_count.at("box"), 3u);
  EXPECT_DOUBLE_EQ(s.class_mean_visible_ratio.at("can"), 0.5);
  EXPECT_DOUBLE_EQ(s.class_mean_visible_ratio.at("box"), (0.2 + 0.975 + 50.0 / 300) / 3);
  EXPECT_DOUBLE_EQ(s.mean_full_px, 840);
  EXPECT_DOUBLE_EQ(s.mean_visible_px, 308);
  // Visible / full in 5 % bins: 0 -> bin 0, 0.1667 -> 3, 0.2 -> 4, 0.975 and 1.0 -> 19.
  EXPECT_EQ(s.visible_ratio.counts[0], 1u);
  EXPECT_EQ(s.visible_ratio.counts[3], 1u);
  EXPECT_EQ(s.visible_ratio.counts[4], 1u);
  EXPECT_EQ(s.visible_ratio.counts[19], 2u);
  // The first visible / image bin holds exactly the bad masks.
  EXPECT_EQ(s.visible_image_ratio.counts[0], s.bad_masks);
  const json j = json::parse(statsJson(s));
  EXPECT_EQ(j["fully_hidden_share"], 0.2);
  const std::string html = statsHtml(s, "three");
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("fully hidden</td><td>1 (20 %)"), std::string::npos);
}

TEST(DatasetStats, CocoFileErrorsNameTheField) {
  TempDir dir;
  auto error = [&](const std::string& text) -> std::string {
    const std::string path = dir.write("c.json", text);
    try {
      readCocoAmodalObjects(path);
    } catch (const InputError& e) {
      return std::string(e.what()).substr(path.size());
    }
    return "no error";
  };
  EXPECT_EQ(error(""), ": byte 1: not valid JSON");
  EXPECT_EQ(error("{\"images\": [], \"categories\": []"), ": byte 32: not valid JSON");
  EXPECT_EQ(error("{\"images\": []}"), ": categories: missing");
  json bad = json::parse(threeImageCoco());
  bad["annotations"][2]["visible_area"] = 5000;
  EXPECT_EQ(error(bad.dump()), ": annotations[2].visible_area: larger than the full area");
  bad = json::parse(threeImageCoco());
  bad["annotations"][4]["image_id"] = 9;
  EXPECT_EQ(error(bad.dump()), ": annotations[4].image_id: no such image");
  bad = json::parse(threeImageCoco());
  bad["annotations"][0]["area"] = -3;
  EXPECT_EQ(error(bad.dump()), ": annotations[0].area: expected a non-negative integer");
}

namespace {

// A one-image BOP folder with one object whose masks are `mask_w` pixels wide.
void writeBop(const TempDir& dir, int mask_w, bool with_info) {
  const std::string scene = "bop/test/000000/";
  dir.write(scene + "rgb/000000.png", "");
  dir.write(scene + "scene_camera.json", R"({"0": {"width": 4, "height": 3}})");
  dir.write(scene + "scene_gt.json", R"({"0": [{"obj_id": 2}]})");
  if (with_info) dir.write(scene + "scene_gt_info.json", R"({"0": [{"px_count_all": 6, "px_count_visib": 2}]})");
  for (const char* folder : {"mask", "mask_visib"})
    dir.write(scene + folder + "/000000_000000.png", encodePng(Image<std::uint8_t>(mask_w, 3, 1, 0)));
}

// The message with which reading such a folder fails, or "no error".
std::string bopError(const Catalog& catalog, int mask_w, bool with_info) {
  TempDir dir;
  writeBop(dir, mask_w, with_info);
  try {
    readBopObjects((dir.path() / "bop").string(), catalog);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(DatasetStats, BopFolderIsReadAndCheckedAgainstItsMasks) {
  const Catalog catalog = Catalog::load(pilepick::testing::sourcePath("configs/catalog.yaml"));
  {
    TempDir dir;
    writeBop(dir, 4, true);
    std::uint64_t images = 0;
    const auto objects = readBopObjects((dir.path() / "bop").string(), catalog, &images);
    ASSERT_EQ(objects.size(), 1u);
    EXPECT_EQ(images, 1u);
    EXPECT_EQ(objects[0].class_name, "soda_can");
    EXPECT_EQ(objects[0].full_px, 6u);
    EXPECT_EQ(objects[0].image_px, 12u);
  }
  EXPECT_NE(bopError(catalog, 4, false).find("scene_gt_info.json: missing: the scene folder is incomplete"),
            std::string::npos);
  EXPECT_NE(bopError(catalog, 5, true).find("000000_000000.png: mask is 5x3, the image 4x3"), std::string::npos);
}
