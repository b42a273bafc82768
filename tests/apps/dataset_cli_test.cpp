#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pilepick/core/rle.h"
#include "pilepick/viz/png.h"
#include "read_back.h"
#include "run_cli.h"

using namespace pilepick;
using namespace pilepick::testing;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json readJson(const fs::path& p) { return json::parse(readAll(p)); }

std::string generate(const std::string& config, const fs::path& out, const std::string& extra, const TempDir& dir) {
  const CliResult r = runPilepick("dataset generate --quiet --config " + config + " --out " + out.string() + " " + extra, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

const char* kSmallConfig =
    "name: small\nsplit: train\npiles: 8\nobjects: 5\nseed: 11\n"
    "noise: {enabled: true}\n";

}  // namespace

TEST(DatasetCli, BopFieldsAreConsistentAndCocoRleDecodesToTheMasks) {
  TempDir dir;
  const fs::path out = dir.path() / "smoke";
  generate(sourcePath("configs/datagen/smoke.yaml"), out, "", dir);
  for (const char* f : {"camera.json", "dataset_info.json", "coco_train.json", "models/models_info.json", "models/obj_000001.ply"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::size_t checked = 0;
  const json coco = readJson(out / "coco_train.json");
  ASSERT_EQ(coco["images"].size(), 3u);
  EXPECT_EQ(coco["categories"].size(), 13u);
  std::map<long, json> images;
  for (const auto& im : coco["images"]) images[im["id"].get<long>()] = im;
  for (const auto& a : coco["annotations"]) {
    for (const char* key : {"segmentation", "visible_mask", "bbox", "visible_bbox", "area", "visible_area",
                            "occluded_rate", "category_id", "iscrowd", "ignore"})
      ASSERT_TRUE(a.contains(key)) << key;
    EXPECT_EQ(a["iscrowd"], a["ignore"]);  // COCO's tools ignore what pilepick ignores
    const json& im = images.at(a["image_id"].get<long>());
    ASSERT_TRUE(fs::exists(out / im["depth_file_name"].get<std::string>()));
    const fs::path scene = out / fs::path(im["file_name"].get<std::string>()).parent_path().parent_path();
    const json info = readJson(scene / "scene_gt_info.json")[std::to_string(im["view_id"].get<int>())];
    const std::size_t k = a["scene_gt_index"];
    const json& o = info[k];
    for (const char* key : {"bbox_obj", "bbox_visib", "px_count_all", "px_count_valid", "px_count_visib", "visib_fract"})
      ASSERT_TRUE(o.contains(key)) << key;
    EXPECT_DOUBLE_EQ(o["visib_fract"].get<double>(), o["px_count_visib"].get<double>() / o["px_count_all"].get<double>());
    EXPECT_LE(o["px_count_valid"], o["px_count_all"]);
    char name[32];
    std::snprintf(name, sizeof name, "%06d_%06zu.png", im["view_id"].get<int>(), k);
    const Image<std::uint8_t> full = readPng((scene / "mask" / name).string());
    const Image<std::uint8_t> visible = readPng((scene / "mask_visib" / name).string());
    std::size_t n_full = 0, n_visible = 0;
    for (std::size_t p = 0; p < full.data.size(); ++p) {
      n_full += full.data[p] == 255;
      n_visible += visible.data[p] == 255;
      ASSERT_TRUE(!visible.data[p] || full.data[p]) << "mask_visib outside mask";
    }
    EXPECT_EQ(o["px_count_all"], n_full);
    EXPECT_EQ(o["px_count_visib"], n_visible);
    EXPECT_EQ(a["area"], n_full);
    // The COCO RLE decodes to the PNG, bit for bit.
    for (const auto& [key, png] : {std::pair{"segmentation", &full}, std::pair{"visible_mask", &visible}}) {
      const Rle rle{a[key]["size"][0], a[key]["size"][1], rleCountsFromString(a[key]["counts"])};
      const Mask m = decodeRle(rle);
      ASSERT_EQ(m.data.size(), png->data.size());
      for (std::size_t p = 0; p < m.data.size(); ++p) ASSERT_EQ(m.data[p] * 255, png->data[p]) << key;
    }
    ++checked;
  }
  EXPECT_GE(checked, 15u);
}

TEST(DatasetCli, SameBytesWhateverThreadsShardsOrInterruptions) {
  TempDir dir;
  const std::string config = dir.write("small.yaml", kSmallConfig);
  const fs::path one = dir.path() / "one", two = dir.path() / "two", shards = dir.path() / "shards",
                 killed = dir.path() / "killed";
  generate(config, one, "--threads 1", dir);
  generate(config, two, "--threads 2", dir);
  const auto reference = fileTree(one);
  EXPECT_GT(reference.size(), 8u * 14);
  EXPECT_EQ(fileTree(two), reference);

  const std::string shard0 = generate(config, shards, "--shard 0/2", dir);
  EXPECT_NE(shard0.find("4 left for other shards"), std::string::npos) << shard0;
  generate(config, shards, "--shard 1/2", dir);
  EXPECT_EQ(fileTree(shards), reference);

  // Kill a run after its second scene, then resume it.
  const fs::path pid_file = dir.path() / "pid";
  std::system((std::string(PILEPICK_EXE) + " dataset generate --quiet --threads 1 --config " + config + " --out " +
               killed.string() + " > /dev/null 2>&1 & echo $! > " + pid_file.string())
                  .c_str());
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::string pid = readAll(pid_file);
  auto complete = [&] {
    int n = 0;
    for (int i = 0; i < 8; ++i) {
      char name[64];
      std::snprintf(name, sizeof name, "train/%06d/scene_coco_amodal.json", i);
      n += fs::exists(killed / name);
    }
    return n;
  };
  for (int wait = 0; wait < 600 && complete() < 2; ++wait) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::system(("kill -9 " + pid + " 2> /dev/null").c_str());
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_LT(complete(), 8) << "the run ended before it could be interrupted";
  EXPECT_FALSE(fs::exists(killed / "coco_train.json"));
  const std::string resumed = generate(config, killed, "--resume", dir);
  EXPECT_NE(resumed.find("kept"), std::string::npos);
  auto after = fileTree(killed);
  // A kill can leave a temporary file behind; it is never mistaken for a finished one.
  for (auto it = after.begin(); it != after.end();) it = it->first.find(".tmp-") != std::string::npos ? after.erase(it) : std::next(it);
  EXPECT_EQ(after, reference);
}

TEST(DatasetCli, BadInputIsRefusedAndNothingIsOverwritten) {
  TempDir dir;
  const fs::path out = dir.path() / "out";
  CliResult r = runPilepick("dataset generate --config " + (dir.path() / "none.yaml").string() + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("none.yaml: cannot open file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));

  const std::string broken = dir.write("broken.yaml", "name: b\npiles: 2\nobjcts: 3\n");
  r = runPilepick("dataset generate --config " + broken + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("broken.yaml: objcts: unknown key"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));

  // A folder holding another dataset is left exactly as it was.
  const std::string a = dir.write("a.yaml", "name: a\npiles: 1\nobjects: 2\nseed: 1\n");
  const std::string b = dir.write("b.yaml", "name: a\npiles: 1\nobjects: 2\nseed: 2\n");
  generate(a, out, "", dir);
  const auto before = fileTree(out);
  r = runPilepick("dataset generate --config " + b + " --out " + out.string() + " --resume", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("dataset_info.json: config: the folder holds another dataset"), std::string::npos) << r.err;
  EXPECT_EQ(fileTree(out), before);
  r = runPilepick("dataset generate --config " + a + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("already holds this dataset; add --resume"), std::string::npos) << r.err;
  dir.write("other/notes.txt", "mine");
  r = runPilepick("dataset generate --config " + a + " --out " + (dir.path() / "other").string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("holds no pilepick dataset"), std::string::npos) << r.err;
  r = runPilepick("dataset generate --config " + a + " --out " + (dir.path() / "x").string() + " --shard 2/2", dir);
  EXPECT_EQ(r.exit_code, 2);
}

TEST(DatasetCli, StatsOnTheGeneratedDataset) {
  TempDir dir;
  const fs::path out = dir.path() / "smoke";
  generate(sourcePath("configs/datagen/smoke.yaml"), out, "", dir);
  const CliResult bop = runPilepick("dataset stats " + out.string(), dir);
  ASSERT_EQ(bop.exit_code, 0) << bop.err;
  const json from_bop = readJson(out / "stats.json");
  const CliResult coco = runPilepick("dataset stats " + (out / "coco_train.json").string() + " --out " + (dir.path() / "c").string(), dir);
  ASSERT_EQ(coco.exit_code, 0) << coco.err;
  const json from_coco = readJson(dir.path() / "c" / "stats.json");
  EXPECT_EQ(from_bop["objects"], from_coco["objects"]);
  EXPECT_EQ(from_bop["occluded"], from_coco["occluded"]);
  EXPECT_EQ(from_bop["classes"], from_coco["classes"]);
  EXPECT_EQ(from_bop["images"], 3);
  EXPECT_TRUE(fs::exists(out / "stats.html"));
}

// A preset's noise share renders that share of its images through the depth noise, the rest
// clean, and each noisy image's parameters stray by its jitter; nothing else changes.
TEST(DatasetCli, ANoiseShareRendersPartOfTheImagesNoisy) {
  TempDir dir;
  const std::string piles = "name: mix\nsplit: train\npiles: 8\nobjects: 4\nseed: 3\n";
  const fs::path clean = dir.path() / "clean", mixed = dir.path() / "mixed";
  generate(dir.write("clean.yaml", piles + "noise: {enabled: false}\n"), clean, "", dir);
  generate(dir.write("mixed.yaml", piles + "noise: {enabled: true, share: 0.5, jitter: 0.3}\n"), mixed, "", dir);
  const json coco = readJson(clean / "coco_train.json");
  int noisy = 0, images = 0;
  for (const auto& im : coco["images"]) {
    const std::string depth = im["depth_file_name"].get<std::string>();
    ++images;
    noisy += readAll(clean / depth) != readAll(mixed / depth);
    // The colour image and the masks are the same: only the depth is noisy.
    EXPECT_EQ(readAll(clean / im["file_name"].get<std::string>()), readAll(mixed / im["file_name"].get<std::string>()));
  }
  EXPECT_EQ(images, 8);
  EXPECT_GT(noisy, 0);
  EXPECT_LT(noisy, images);
  const CliResult bad = runPilepick("dataset generate --quiet --config " +
                                        dir.write("bad.yaml", piles + "noise: {share: 1.5}\n") + " --out " +
                                        (dir.path() / "bad").string(),
                                    dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("noise.share"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir.path() / "bad" / "coco_train.json"));
}
