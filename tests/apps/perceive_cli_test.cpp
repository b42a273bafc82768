// pilepick perceive: on the default scene, on a recorded frame and its bad variants.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fixture_model.h"
#include "pilepick/core/pcd_writer.h"
#include "pilepick/core/rle.h"
#include "run_cli.h"

using namespace pilepick;
using namespace pilepick::testing;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const fs::path kFrame = sourcePath("datasets/regression/box_on_box");

json masks() {
  std::ifstream in(kFrame / "masks.json");
  return json::parse(in);
}

std::string recordedArgs(const std::string& cloud, const std::string& masks_file) {
  return "perceive --cloud " + cloud + " --camera " + (kFrame / "camera.yaml").string() + " --masks " + masks_file;
}

void expectRejected(const TempDir& dir, const std::string& args, const std::string& file, const std::string& message) {
  const fs::path out = dir.path() / "out";
  const CliResult r = runPilepick(args + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_EQ(r.err.rfind(file, 0), 0u) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "output left behind";
}

}  // namespace

TEST(PerceiveCli, TheDefaultSceneGivesEveryFile) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  const CliResult r = runPilepick("perceive " + sourcePath("datasets/scenes/demo.yaml") + " --out " + out.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"segments.json", "occlusion.json", "occlusion.dot", "segments.pcd", "occupancy.bt", "occupancy.ot",
                        "overlay.png", "cloud.pcd", "camera.yaml", "instances.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream in(out / "segments.json");
  const json s = json::parse(in);
  // The tuna can is hidden under the cereal box: the oracle (visible objects only) omits it.
  ASSERT_EQ(s["segments"].size(), 11u);
  int covered = 0;
  for (const auto& seg : s["segments"]) covered += !seg["uncovered"].get<bool>();
  EXPECT_GE(covered, 5);
}

TEST(PerceiveCli, BadRecordedInputIsRejectedWithOneLine) {
  const TempDir dir;
  const std::string cloud = (kFrame / "cloud.pcd").string();

  json wrong_size = masks();
  wrong_size[0]["segmentation"]["size"] = {48, 64};
  expectRejected(dir, recordedArgs(cloud, dir.write("size.json", wrong_size.dump())), dir.path().string() + "/size.json",
                 "[0].segmentation");

  json unknown_class = masks();
  unknown_class[1]["category_id"] = 99;
  expectRejected(dir, recordedArgs(cloud, dir.write("class.json", unknown_class.dump())),
                 dir.path().string() + "/class.json", "[1].category_id: class 99 is not in the catalog");

  const std::string masks_file = (kFrame / "masks.json").string();
  Image<float> nan_cloud(160, 120, 3, NAN);
  expectRejected(dir, recordedArgs(dir.write("nan.pcd", encodePcd(nan_cloud, nullptr)), masks_file),
                 dir.path().string() + "/nan.pcd", "no finite point");

  // Unorganized, so projected into the camera's image: where none of its points falls.
  Image<float> row(160 * 120, 1, 3, 0.5f);
  expectRejected(dir, recordedArgs(dir.write("row.pcd", encodePcd(row, nullptr)), masks_file),
                 dir.path().string() + "/row.pcd", "no point falls into the camera's image");

  std::ifstream in(cloud, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  expectRejected(dir, recordedArgs(dir.write("cut.pcd", bytes.substr(0, bytes.size() / 2)), masks_file),
                 dir.path().string() + "/cut.pcd", "DATA");
}

TEST(PerceiveCli, AnEmptyMaskIsReportedAsAHiddenSegment) {
  const TempDir dir;
  json m = masks();
  json empty = m[0];
  empty["segmentation"]["counts"] = rleCountsToString({160 * 120});
  m.push_back(empty);
  const fs::path out = dir.path() / "out";
  const CliResult r = runPilepick(recordedArgs((kFrame / "cloud.pcd").string(), dir.write("m.json", m.dump())) +
                                      " --out " + out.string(),
                                  dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out / "segments.json");
  const json s = json::parse(in);
  ASSERT_EQ(s["segments"].size(), 3u);
  EXPECT_EQ(s["segments"][2]["visible_points"], 0);
  EXPECT_EQ(s["segments"][2]["full_pixels"], 0);
}

TEST(PerceiveCli, RecordedCloudsWorkWithTheClusterSegmenter) {
  const fs::path folder = sourcePath("../shared/recorded");
  if (!fs::is_directory(folder)) GTEST_SKIP() << "no recorded clouds at " << folder;
  for (const auto& e : fs::directory_iterator(folder)) {
    if (e.path().extension() != ".pcd") continue;
    const TempDir dir;
    const fs::path out = dir.path() / "out";
    const CliResult r = runPilepick("perceive --cloud " + e.path().string() + " --segmenter cluster --out " + out.string(), dir);
    ASSERT_EQ(r.exit_code, 0) << e.path() << ": " << r.err;
    std::ifstream in(out / "segments.json");
    const json s = json::parse(in);
    EXPECT_GE(s["segments"].size(), 1u) << e.path();
    for (const auto& seg : s["segments"]) EXPECT_GT(seg["visible_points"].get<int>(), 100) << e.path();
  }
}

// Perception cuts the net's full masks lower than 0.5 so their hidden parts reach under the
// occluders; the cut is the user's to choose.
TEST(PerceiveCli, ALowerMaskThresholdGivesLargerFullMasks) {
  const TempDir dir;
  auto fullPixels = [&](const std::string& threshold) {
    const fs::path out = dir.path() / ("t" + threshold);
    const CliResult r = runPilepick("perceive " + sourcePath("datasets/scenes/demo.yaml") + " --segmenter net --mask-threshold " +
                                        threshold + " --out " + out.string(),
                                    dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(out / "segments.json");
    const json s = json::parse(in);
    std::vector<long> px;
    for (const auto& seg : s["segments"]) px.push_back(seg["full_pixels"].get<long>());
    return px;
  };
  const std::vector<long> tight = fullPixels("0.5"), loose = fullPixels("0.2");
  ASSERT_EQ(tight.size(), loose.size());
  ASSERT_FALSE(tight.empty());
  long sum_tight = 0, sum_loose = 0;
  for (std::size_t i = 0; i < tight.size(); ++i) {
    EXPECT_GE(loose[i], tight[i]) << "segment " << i;
    sum_tight += tight[i];
    sum_loose += loose[i];
  }
  EXPECT_GT(sum_loose, sum_tight * 103 / 100);
}

TEST(PerceiveCli, AMaskReachGrowsTheNetsMasksByWhatTheyOwn) {
  const TempDir dir;
  struct Pixels {
    std::vector<long> full, visible;
  };
  auto pixels = [&](const std::string& reach) {
    const fs::path out = dir.path() / ("r" + reach);
    // A model without a seen head: the reach grows only masks that say nothing of what is seen.
    const CliResult r = runPilepick("perceive " + sourcePath("datasets/scenes/demo.yaml") + " --segmenter net --model " +
                                        fixtureModel() + " --mask-reach " + reach + " --out " + out.string(),
                                    dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(out / "segments.json");
    const json s = json::parse(in);
    Pixels px;
    for (const auto& seg : s["segments"]) {
      px.full.push_back(seg["full_pixels"].get<long>());
      px.visible.push_back(seg["visible_pixels"].get<long>());
    }
    return px;
  };
  const Pixels as_cut = pixels("0"), reaching = pixels("8");
  ASSERT_EQ(as_cut.full.size(), reaching.full.size());
  ASSERT_FALSE(as_cut.full.empty());
  long grown = 0, moved = 0;
  for (std::size_t i = 0; i < as_cut.full.size(); ++i) {
    EXPECT_GE(reaching.full[i], as_cut.full[i]) << "segment " << i;  // a mask only takes in what it owns
    EXPECT_LE(reaching.visible[i], reaching.full[i]) << "segment " << i;
    grown += reaching.full[i] - as_cut.full[i];
    moved += std::abs(reaching.visible[i] - as_cut.visible[i]);
  }
  EXPECT_GT(grown, 1000);
  EXPECT_GT(moved, 1000);
  const CliResult bad = runPilepick("perceive " + sourcePath("datasets/scenes/demo.yaml") + " --mask-reach 60 --out " +
                                        (dir.path() / "bad").string(),
                                    dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--mask-reach"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir.path() / "bad"));
}

// The cup standing in the bowl scores under the score perception keeps; perceived for the
// bowl, the net keeps what lies on it, so the folder holds the cup and a decision read from
// it takes the cup out first, with the evidence of how it was found.
TEST(PerceiveCli, PerceivedForTheBowlTheFolderHoldsTheCupStandingInIt) {
  const TempDir dir;
  auto classes = [&](const std::string& name, const std::string& args) {
    const fs::path out = dir.path() / name;
    const CliResult r = runPilepick("perceive " + sourcePath("datasets/scenes/demo.yaml") + args + " --out " + out.string(), dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(out / "segments.json");
    const json s = json::parse(in);
    std::vector<std::string> names;
    for (const auto& seg : s["segments"]) names.push_back(seg["class"]);
    return std::make_pair(names, s);
  };
  const auto count = [](const std::vector<std::string>& names, const char* c) { return std::count(names.begin(), names.end(), c); };
  // The true masks look for nothing: their folder names no target.
  EXPECT_FALSE(classes("oracle", " --segmenter oracle --target bowl").second.contains("target"));
  const auto [plain, plain_json] = classes("plain", " --segmenter net");
  EXPECT_EQ(count(plain, "cup"), 0);
  EXPECT_FALSE(plain_json.contains("target"));
  const auto [looked, looked_json] = classes("bowl", " --segmenter net --target bowl");
  EXPECT_EQ(count(looked, "cup"), 1);
  EXPECT_EQ(looked.size(), plain.size() + 1);
  EXPECT_EQ(looked_json["target"], "bowl");
  const std::string second_look = looked_json.value("second_look", "");
  EXPECT_NE(second_look.find("cup"), std::string::npos) << second_look;

  const fs::path decided = dir.path() / "decided";
  const CliResult d = runPilepick("decide --perception " + (dir.path() / "bowl").string() + " --target bowl --out " + decided.string(), dir);
  ASSERT_EQ(d.exit_code, 0) << d.err;
  std::ifstream in(decided / "decision.json");
  const json decision = json::parse(in);
  EXPECT_EQ(decision["next_action"]["grasp"]["class"], "cup");
  ASSERT_FALSE(decision["evidence"].empty());
  EXPECT_EQ(decision["evidence"][0], second_look);

  expectRejected(dir, "perceive " + sourcePath("datasets/scenes/demo.yaml") + " --segmenter net --target plate", "--target",
                 "unknown class 'plate'");
}
