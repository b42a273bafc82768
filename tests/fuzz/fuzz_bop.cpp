// BOP split folders: one scene of one image with one object; each input edits one of its
// files (scene_gt.json, scene_gt_info.json, scene_camera.json, the colour image, the two
// masks, dataset_info.json), see TemplateFolder.
#include "fuzz_file.h"
#include "pilepick/dataset/bop_reader.h"
#include "pilepick/viz/png.h"

namespace {

pilepick::fuzz::TemplateFolder makeSplit() {
  using pilepick::Image;
  const auto root = pilepick::fuzz::freshFolder("bop");
  const auto scene = root / "train" / "000000";
  for (const char* sub : {"rgb", "mask", "mask_visib"}) std::filesystem::create_directories(scene / sub);
  Image<std::uint8_t> rgb(8, 6, 3, 90), mask(8, 6, 1, 0);
  for (int y = 1; y < 4; ++y)
    for (int x = 1; x < 5; ++x) mask.at(x, y) = 255;
  using pilepick::fuzz::writeBytes;
  writeBytes((scene / "rgb/000000.png").string(), pilepick::encodePng(rgb));
  writeBytes((scene / "mask/000000_000000.png").string(), pilepick::encodePng(mask));
  writeBytes((scene / "mask_visib/000000_000000.png").string(), pilepick::encodePng(mask));
  writeBytes((scene / "scene_gt.json").string(),
             R"({"0": [{"cam_R_m2c": [1, 0, 0, 0, 1, 0, 0, 0, 1], "cam_t_m2c": [0, 0, 500], "obj_id": 1}]})");
  writeBytes((scene / "scene_gt_info.json").string(),
             R"({"0": [{"bbox_obj": [1, 1, 4, 3], "bbox_visib": [1, 1, 4, 3], "px_count_all": 12, )"
             R"("px_count_valid": 12, "px_count_visib": 12, "visib_fract": 1.0}]})");
  writeBytes((scene / "scene_camera.json").string(),
             R"({"0": {"cam_K": [10, 0, 4, 0, 10, 3, 0, 0, 1], "depth_scale": 1.0, "width": 8, "height": 6}})");
  writeBytes((root / "dataset_info.json").string(), R"({"config": {"min_visible_fraction": 0.01}})");
  return {root, {"train/000000/scene_gt.json", "train/000000/scene_gt_info.json", "train/000000/scene_camera.json",
                 "train/000000/rgb/000000.png", "train/000000/mask/000000_000000.png",
                 "train/000000/mask_visib/000000_000000.png", "dataset_info.json"}};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static pilepick::fuzz::TemplateFolder split = makeSplit();
  return split.run(data, size, [] { pilepick::readBopSplit((split.root() / "train").string()); });
}
