// pilepick paste as a user runs it, from the photos pilepick renders itself: extract,
// review list, generate; the dataset is one that dataset stats and train read unchanged,
// the same whatever the threads or shards, and bad input is refused in one line.
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pilepick/core/rle.h"
#include "read_back.h"
#include "run_cli.h"

using namespace pilepick;
using namespace pilepick::testing;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

void ok(const std::string& args, const TempDir& dir) {
  const CliResult r = runPilepick(args, dir);
  ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.err;
}

// Photos of three classes and four backgrounds, extracted once for every test.
struct Inputs {
  TempDir dir;
  fs::path photos, backgrounds, objects;
  Inputs() {
    ok("paste photos --views 3 --classes soda_can,cereal_box,mug --backgrounds 4 --out " + dir.path().string(), dir);
    photos = dir.path() / "photos";
    backgrounds = dir.path() / "backgrounds";
    objects = dir.path() / "objects";
    ok("paste extract --photos " + photos.string() + " --out " + objects.string(), dir);
  }
};

const Inputs& inputs() {
  static const Inputs in;
  return in;
}

std::string generateArgs(const fs::path& objects, const fs::path& out, int images = 6, const std::string& size = "320x240") {
  return "paste generate --quiet --objects " + objects.string() + " --backgrounds " + inputs().backgrounds.string() +
         " --images " + std::to_string(images) + " --per-image 12 --seed 4 --size " + size + " --out " + out.string();
}

Mask maskOf(const json& rle) { return decodeRle({rle["size"][0], rle["size"][1], rleCountsFromString(rle["counts"])}); }

}  // namespace

TEST(PasteCli, ExtractWritesCutOutsAReviewSheetAndTheDoubtfulOnesRejected) {
  const Inputs& in = inputs();
  const json objects = json::parse(readAll(in.objects / "objects.json"));
  ASSERT_EQ(objects["objects"].size(), 9u);
  const std::string rejected = readAll(in.objects / "rejected.txt");
  for (const auto& o : objects["objects"]) {
    const std::string name = o["name"];
    EXPECT_EQ(o["doubt"] != "", rejected.find("\n" + name + " ") != std::string::npos) << name;
    if (!o["cutout"].is_null()) EXPECT_TRUE(fs::exists(in.objects / o["cutout"].get<std::string>())) << name;
  }
  EXPECT_TRUE(fs::exists(in.objects / "review.png"));
  EXPECT_NE(readAll(in.objects / "review.html").find("soda_can/view_00"), std::string::npos);
}

TEST(PasteCli, TheDatasetHoldsFullAndVisibleMasksAndReadsAsAnyPilepickDataset) {
  const Inputs& in = inputs();
  const TempDir dir;
  const fs::path out = dir.path() / "paste";
  ok(generateArgs(in.objects, out), dir);
  const json coco = json::parse(readAll(out / "coco_train.json"));
  ASSERT_EQ(coco["images"].size(), 6u);
  std::map<long, std::vector<const json*>> by_image;
  for (const auto& a : coco["annotations"]) by_image[a["image_id"].get<long>()].push_back(&a);
  std::size_t covered = 0;
  for (const auto& [image, annotations] : by_image) {
    Mask union_visible;
    for (const json* a : annotations) {
      const Mask full = maskOf((*a)["segmentation"]), visible = maskOf((*a)["visible_mask"]);
      if (union_visible.data.empty()) union_visible = Mask(full.width, full.height, 1, 0);
      for (std::size_t p = 0; p < full.data.size(); ++p) {
        ASSERT_TRUE(!visible.data[p] || full.data[p]) << "a visible pixel outside the full mask";
        ASSERT_FALSE(visible.data[p] && union_visible.data[p]) << "two objects seen at one pixel";
        union_visible.data[p] |= visible.data[p];
      }
      if ((*a)["visible_area"] == 0) {
        ++covered;
        EXPECT_EQ((*a)["ignore"], 1) << "a paste covered entirely must be flagged";
      }
    }
  }
  EXPECT_GT(covered, 0u) << "twelve pastes on a small image: some are covered entirely";
  // The 3D generator's readers and the trainer take it as it is.
  ok("dataset stats " + out.string(), dir);
  const std::string train = dir.write("train.yaml", "name: paste\ndataset: " + (out / "coco_train.json").string() +
                                                        "\nannotation: full\ninput: rgbd\ninput_size: [64, 48]\nwidth: 8\n"
                                                        "epochs: 1\nbatch: 2\nseed: 1\nmodel: " + (dir.path() / "m.pt").string() + "\n");
  ok("train --threads 1 --config " + train, dir);
}

TEST(PasteCli, TheSameSeedGivesTheSameBytesWhateverTheThreadsOrShards) {
  const Inputs& in = inputs();
  const TempDir dir;
  const fs::path one = dir.path() / "one", two = dir.path() / "two", shards = dir.path() / "shards";
  ok(generateArgs(in.objects, one) + " --threads 1", dir);
  ok(generateArgs(in.objects, two) + " --threads 2", dir);
  ok(generateArgs(in.objects, shards) + " --shard 0/2", dir);
  EXPECT_FALSE(fs::exists(shards / "coco_train.json")) << "merged before the other shard";
  ok(generateArgs(in.objects, shards) + " --shard 1/2", dir);
  const auto reference = fileTree(one);
  EXPECT_EQ(fileTree(two), reference);
  EXPECT_EQ(fileTree(shards), reference);
  // A second run into a finished folder wants --resume, and then keeps everything.
  const CliResult again = runPilepick(generateArgs(in.objects, one), dir);
  EXPECT_EQ(again.exit_code, 2);
  ok(generateArgs(in.objects, one) + " --resume", dir);
  EXPECT_EQ(fileTree(one), reference);
}

TEST(PasteCli, RejectedObjectsAreLeftOut) {
  const Inputs& in = inputs();
  const TempDir dir;
  const fs::path objects = dir.path() / "objects", out = dir.path() / "paste";
  fs::copy(in.objects, objects, fs::copy_options::recursive);
  std::ofstream(objects / "rejected.txt", std::ios::app) << "mug/view_00\nmug/view_01\nmug/view_02\n";
  ok(generateArgs(objects, out), dir);
  const json coco = json::parse(readAll(out / "coco_train.json"));
  for (const auto& c : coco["categories"]) EXPECT_NE(c["name"], "mug");
  ASSERT_FALSE(coco["annotations"].empty());
}

TEST(PasteCli, BadInputIsRefusedInOneLineAndNothingIsWritten) {
  const Inputs& in = inputs();
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  auto expectRefused = [&](const std::string& args, const std::string& words) {
    const CliResult r = runPilepick(args, dir);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  };
  // An empty class folder, a photo that is no image.
  fs::create_directories(dir.path() / "empty/bowl");
  expectRefused("paste extract --photos " + (dir.path() / "empty").string() + " --out " + out.string(), "holds no photos");
  fs::create_directories(dir.path() / "broken/bowl");
  std::ofstream(dir.path() / "broken/bowl/a.png") << "not a png";
  expectRefused("paste extract --photos " + (dir.path() / "broken").string() + " --out " + out.string(), "a.png: not a readable PNG");
  fs::create_directories(dir.path() / "unknown/teapot");
  expectRefused("paste extract --photos " + (dir.path() / "unknown").string() + " --out " + out.string(), "not a class of the catalog");
  // A background smaller than the images, no images, no objects pasted.
  expectRefused(generateArgs(in.objects, out, 6, "1024x768"), "smaller than the images");
  expectRefused(generateArgs(in.objects, out, 0), "--images: must be at least 1");
  expectRefused("paste generate --objects " + in.objects.string() + " --backgrounds " + in.backgrounds.string() +
                    " --images 2 --per-image 0 --seed 1 --out " + out.string(),
                "--per-image: must be at least 1");
  expectRefused("paste generate --objects " + in.photos.string() + " --backgrounds " + in.backgrounds.string() +
                    " --images 2 --per-image 2 --seed 1 --out " + out.string(),
                "objects.json: missing");
}
