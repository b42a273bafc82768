// pilepick decide and eval-decisions as a user runs them.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

using namespace pilepick::testing;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json load(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

const std::string kDemo = sourcePath("datasets/scenes/demo.yaml");

}  // namespace

TEST(DecideCli, TheBowlUnderTheCupGivesAGraspOfTheCupFirst) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  const CliResult r = runPilepick("decide " + kDemo + " --target bowl --out " + out.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json d = load(out / "decision.json");
  EXPECT_EQ(d["next_action"]["kind"], "grasp");
  EXPECT_EQ(d["next_action"]["grasp"]["class"], "cup");
  ASSERT_EQ(d["picking_order"].size(), 2u);
  EXPECT_EQ(d["picking_order"][0]["class"], "cup");
  EXPECT_EQ(d["picking_order"][1]["class"], "bowl");
  EXPECT_TRUE(fs::exists(out / "decision.png"));
}

TEST(DecideCli, AHiddenTargetGivesASweepInsideTheBin) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  // The tuna can lies entirely under the cereal box.
  const CliResult r = runPilepick("decide " + kDemo + " --target tuna_can --out " + out.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json d = load(out / "decision.json");
  ASSERT_EQ(d["next_action"]["kind"], "sweep");
  for (const char* end : {"start", "end"}) {
    const json& p = d["next_action"]["sweep"][end];
    EXPECT_LT(std::abs(p[0].get<double>()), 0.20) << end;
    EXPECT_LT(std::abs(p[1].get<double>()), 0.15) << end;
  }
}

TEST(DecideCli, APerceptionFolderGivesTheSameDecisionAsTheScene) {
  const TempDir dir;
  const fs::path perception = dir.path() / "perception", a = dir.path() / "a", b = dir.path() / "b";
  ASSERT_EQ(runPilepick("perceive " + kDemo + " --out " + perception.string(), dir).exit_code, 0);
  ASSERT_EQ(runPilepick("decide " + kDemo + " --target bowl --out " + a.string(), dir).exit_code, 0);
  const CliResult r = runPilepick("decide --perception " + perception.string() + " --target bowl --out " + b.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(load(a / "decision.json")["picking_order"], load(b / "decision.json")["picking_order"]);
  EXPECT_EQ(load(a / "decision.json")["next_action"]["grasp"]["segment"],
            load(b / "decision.json")["next_action"]["grasp"]["segment"]);
}

TEST(DecideCli, BadInputIsRejectedWithOneLine) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  CliResult r = runPilepick("decide " + kDemo + " --target teapot --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--target: unknown class 'teapot'"), std::string::npos) << r.err;

  fs::create_directories(dir.path() / "empty");
  r = runPilepick("decide --perception " + (dir.path() / "empty").string() + " --target bowl --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("segments.json"), std::string::npos) << r.err;

  // A perception made by another camera than the scene's.
  const fs::path perception = dir.path() / "p";
  ASSERT_EQ(runPilepick("perceive " + sourcePath("datasets/regression/scenes/demo_small.yaml") + " --out " + perception.string(), dir).exit_code, 0);
  r = runPilepick("decide " + kDemo + " --perception " + perception.string() + " --target bowl --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("another camera"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(EvalDecisionsCli, TheSmokeRunFindsEveryVisibleTarget) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  const CliResult r =
      runPilepick("eval-decisions --config " + sourcePath("configs/eval/smoke.yaml") + " --scenes --out " + out.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json runs = load(out / "decisions_eval.json");
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0]["segmenter"], "oracle");
  EXPECT_EQ(runs[0]["piles"], 4);
  EXPECT_DOUBLE_EQ(runs[0]["finds_target"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(runs[0]["false_sweeps"].get<double>(), 0.0);
  EXPECT_GE(runs[0]["correct_object_to_pick"].get<double>(), 0.75);
  EXPECT_TRUE(fs::exists(out / "decisions_eval.md"));
  // One line per pile, each naming the target and whether the decision was right.
  std::ifstream lines(out / "decisions_piles.jsonl");
  int n = 0, correct = 0;
  json first;
  for (std::string line; std::getline(lines, line); ++n) {
    const json pile = json::parse(line);
    EXPECT_FALSE(pile["target"].get<std::string>().empty());
    EXPECT_TRUE(pile["edges"].is_array());
    if (pile["found"].get<bool>()) EXPECT_TRUE(pile["truth"]["target_blockers"].is_array());
    correct += pile["correct"].get<bool>();
    if (n == 0) first = pile;
  }
  EXPECT_EQ(n, 4);
  EXPECT_DOUBLE_EQ(correct / 4.0, runs[0]["correct_object_to_pick"].get<double>());
  // Each pile is written as a scene; deciding on it again names the same object.
  const fs::path replay = dir.path() / "replay";
  ASSERT_EQ(runPilepick("decide " + (out / "piles" / "pile_000.yaml").string() + " --target " + first["target"].get<std::string>() +
                            " --out " + replay.string(),
                        dir)
                .exit_code,
            0);
  const json d = load(replay / "decision.json");
  EXPECT_EQ(d["next_object"], first["next_object"].is_null() ? json(-1) : first["next_object"]["segment"]);
}

TEST(EvalDecisionsCli, AMaskThresholdOutOfRangeIsRejectedWithOneLine) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  const std::string config = dir.write("bad.yaml", "name: bad\npiles: 1\nsegmenters: [net]\nmask_threshold: 1.5\n");
  const CliResult r = runPilepick("eval-decisions --config " + config + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml: mask_threshold: must be in"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
}
