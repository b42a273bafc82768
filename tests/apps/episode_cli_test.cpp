// pilepick episode as a user runs it: the closed loop on dropped piles and a scene file,
// its record and pictures, replayed byte for byte, and bad input refused.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "read_back.h"
#include "run_cli.h"

using namespace pilepick::testing;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json episode(const std::string& args, const fs::path& out, const TempDir& dir) {
  const CliResult r = runPilepick("episode " + args + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return load(out / "episode.json");
}

TEST(EpisodeCli, ATargetOnTopIsOutAfterOneStep) {
  const TempDir dir;
  const fs::path out = dir.path() / "episode";
  const json e = episode("--seed 1 --objects 6 --target cereal_box", out, dir);
  EXPECT_TRUE(e["success"]);
  EXPECT_EQ(e["end"], "target out");
  EXPECT_EQ(e["actions"], 1);
  ASSERT_EQ(e["steps"].size(), 1u);
  const json& step = e["steps"][0];
  EXPECT_EQ(step["decided"]["action"], "grasp");
  EXPECT_TRUE(step["planned"]["found"]);
  EXPECT_TRUE(step["executed"]["holds_on_true_shape"]);
  EXPECT_EQ(step["executed"]["removed"], "cereal_box");
  EXPECT_EQ(e["fell_out"], 0);
  for (const char* f : {"contact.png", "times.json", "steps/00/decision.png", "steps/00/decision.json", "steps/00/plan.json",
                        "steps/00/occupancy.ot", "steps/00/view.png", "steps/00/view.html"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  // The same pile and seed replay the same episode, to the byte.
  const fs::path again = dir.path() / "again";
  episode("--seed 1 --objects 6 --target cereal_box", again, dir);
  EXPECT_EQ(readAll(out / "episode.json"), readAll(again / "episode.json"));
}

// A scene file of the default scene's bin and camera holding `objects` (YAML list items).
fs::path sceneWith(const std::string& objects, const std::string& name, const TempDir& dir) {
  std::string scene = readAll(sourcePath("datasets/scenes/demo.yaml"));
  scene.erase(scene.find("objects:"));
  const fs::path file = dir.path() / name;
  std::ofstream(file) << scene << "objects:\n" << objects;
  return file;
}

TEST(EpisodeCli, ATargetUnderTwoObjectsIsOutAfterThreePicksInTheRightOrder) {
  const TempDir dir;
  // A mint box on the floor, a toothpaste box lying across it, a second one across that.
  const fs::path file = sceneWith(
      "  - class: mint_box\n    pose: {position: [0.05, 0.0, 0.0105], quaternion: [1, 0, 0, 0]}\n"
      "  - class: toothpaste_box\n    pose: {position: [0.05, 0.0, 0.0405], quaternion: [0.7071068, 0.7071068, 0, 0]}\n"
      "  - class: toothpaste_box\n    pose: {position: [0.05, 0.03, 0.0825], quaternion: [0.7071068, 0, 0.7071068, 0]}\n",
      "stack.yaml", dir);
  const json e = episode(file.string() + " --target mint_box", dir.path() / "episode", dir);
  EXPECT_TRUE(e["success"]);
  EXPECT_EQ(e["actions"], 3);
  EXPECT_EQ(e["wrong_picks"], 0);
  ASSERT_EQ(e["steps"].size(), 3u);
  // The top box first (object 2 of the pile), then the one under it (object 1 then), then the target.
  EXPECT_EQ(e["steps"][0]["executed"]["grasped_object"], 2);
  EXPECT_EQ(e["steps"][1]["executed"]["grasped_object"], 1);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(e["steps"][k]["executed"]["removed"], "toothpaste_box") << k;
    EXPECT_FALSE(e["steps"][k]["executed"]["wrong_pick"]) << k;
  }
  EXPECT_EQ(e["steps"][2]["executed"]["removed"], "mint_box");
  EXPECT_EQ(e["fell_out"], 0);
}

TEST(EpisodeCli, AFullyHiddenTargetIsFoundAfterASweep) {
  const TempDir dir;
  // A mint box entirely under a cereal box lying flat, and a mug beside them.
  const fs::path file = sceneWith(
      "  - class: mint_box\n    pose: {position: [0.05, 0.0, 0.0105], quaternion: [1, 0, 0, 0]}\n"
      "  - class: cereal_box\n    pose: {position: [0.05, 0.0, 0.047], quaternion: [0.5, 0.5, 0.5, 0.5]}\n"
      "  - class: mug\n    pose: {position: [-0.12, 0.06, 0.05], quaternion: [1, 0, 0, 0]}\n",
      "hidden.yaml", dir);
  const json e = episode(file.string() + " --target mint_box --steps 3", dir.path() / "episode", dir);
  ASSERT_GE(e["steps"].size(), 2u);
  EXPECT_FALSE(e["steps"][0]["seen"]["target_seen"]);
  EXPECT_EQ(e["steps"][0]["decided"]["action"], "sweep");
  EXPECT_TRUE(e["steps"][0]["planned"]["found"]);
  // The sweeps are guarded moves: one may stop where the boxes jam, and the next goes on.
  bool seen = false;
  for (const json& s : e["steps"]) seen = seen || s["seen"]["target_seen"].get<bool>();
  EXPECT_TRUE(seen);
  EXPECT_EQ(e["fell_out"], 0);
}

void expectRefused(const std::string& args, const std::string& words) {
  const TempDir dir;
  const fs::path out = dir.path() / "episode";
  const CliResult r = runPilepick("episode " + args + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out / "episode.json"));
}

TEST(EpisodeCli, BadInputIsRefusedInOneLine) {
  expectRefused("--seed 1 --objects 6 --target cereal_box --policy greedy", "--policy: \"greedy\" is not a policy");
  expectRefused("--seed 1 --objects 6 --target unicorn", "unicorn");
  expectRefused("--seed 1 --objects 6 --target cereal_box --steps 0", "--steps: must be 1..1000");
  expectRefused("--seed 1 --objects 6 --target bowl", "objects: no bowl in the pile");
  expectRefused("--seed 1 --objects 6 --target cereal_box --segmenter cluster", "--segmenter");
}

}  // namespace
