// pilepick plan as a user runs it: on the default scene, on a saved perception (its .bt
// read back), on a recorded cloud, and on bad input.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "read_back.h"
#include "run_cli.h"

using namespace pilepick::testing;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string kDemo = sourcePath("datasets/scenes/demo.yaml");

TEST(PlanCli, TheDefaultScenesGraspOfTheBowlIsPlannedAndDrawn) {
  const TempDir dir;
  const fs::path out = dir.path() / "plan";
  const CliResult r = runPilepick("plan " + kDemo + " --target bowl --out " + out.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json plan = load(out / "plan.json");
  const json decision = load(out / "decision.json");
  EXPECT_EQ(plan["action"], decision["next_action"]["kind"]);
  // The cup stands in the bowl: it goes first, lifted out and carried to the drop-off.
  ASSERT_TRUE(plan["found"]) << plan["reason"];
  EXPECT_EQ(plan["class"], "cup");
  EXPECT_EQ(plan["waypoints"].front()["kind"], "start");
  EXPECT_EQ(plan["waypoints"].back()["kind"], "transfer");
  EXPECT_EQ(plan["statistics"]["validator_rejections"], 0);
  for (const char* f : {"path.ply", "plan.png", "decision.png"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_EQ(readAll(out / "path.ply").rfind("ply\nformat ascii 1.0\n", 0), 0u);
}

TEST(PlanCli, ASavedPerceptionGivesTheSamePlanAsTheScene) {
  const TempDir dir;
  const fs::path perceived = dir.path() / "perceived", direct = dir.path() / "direct", saved = dir.path() / "saved";
  ASSERT_EQ(runPilepick("perceive " + kDemo + " --out " + perceived.string(), dir).exit_code, 0);
  ASSERT_EQ(runPilepick("plan " + kDemo + " --target mug --out " + direct.string(), dir).exit_code, 0);
  const CliResult r = runPilepick("plan --perception " + perceived.string() + " --target mug --out " + saved.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json a = load(direct / "plan.json"), b = load(saved / "plan.json");
  EXPECT_EQ(a["found"], b["found"]);
  EXPECT_EQ(a["reason"], b["reason"]);
  ASSERT_EQ(a["waypoints"].size(), b["waypoints"].size());
  // The folder holds what perceive made to a micrometre: the plan is the same to that.
  for (std::size_t k = 0; k < a["waypoints"].size(); ++k) {
    const json &wa = a["waypoints"][k], &wb = b["waypoints"][k];
    EXPECT_EQ(wa["kind"], wb["kind"]) << k;
    EXPECT_EQ(wa["holding"], wb["holding"]) << k;
    EXPECT_NEAR(wa["time"].get<double>(), wb["time"].get<double>(), 1e-5) << k;
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(wa["pose"]["position"][i].get<double>(), wb["pose"]["position"][i].get<double>(), 1e-5) << k;
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(wa["pose"]["quaternion"][i].get<double>(), wb["pose"]["quaternion"][i].get<double>(), 1e-5) << k;
  }
}

TEST(PlanCli, TheSameSeedGivesTheSamePathBytes) {
  const TempDir dir;
  const auto plan = [&](const std::string& name) {
    const fs::path out = dir.path() / name;
    EXPECT_EQ(runPilepick("plan " + kDemo + " --target mug --seed 5 --out " + out.string(), dir).exit_code, 0);
    return readAll(out / "path.ply");
  };
  const std::string first = plan("a");
  EXPECT_FALSE(first.empty());
  EXPECT_EQ(first, plan("b"));
}

TEST(PlanCli, ARecordedCloudsPerceptionIsPlannedOn) {
  const fs::path cloud = sourcePath("../shared/recorded/milk_cartoon_all_small_clorox.pcd");
  if (!fs::exists(cloud)) GTEST_SKIP() << "no recorded cloud at " << cloud;
  const TempDir dir;
  const fs::path perceived = dir.path() / "perceived", out = dir.path() / "plan";
  ASSERT_EQ(runPilepick("perceive --cloud " + cloud.string() + " --segmenter net --out " + perceived.string(), dir).exit_code, 0);
  std::string target = "shampoo_bottle";
  for (const auto& s : load(perceived / "segments.json")["segments"])
    if (s["class"] != "object") {
      target = s["class"];
      break;
    }
  const CliResult r = runPilepick("plan --perception " + perceived.string() + " --target " + target + " --out " + out.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json plan = load(out / "plan.json");
  EXPECT_TRUE(plan["found"] || !plan["reason"].get<std::string>().empty());
  EXPECT_EQ(plan["statistics"]["validator_rejections"], 0);
}

void expectRejected(const TempDir& dir, const std::string& args, const std::string& names) {
  const fs::path out = dir.path() / "rejected";
  const CliResult r = runPilepick(args + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out)) << args;
}

TEST(PlanCli, BadInputIsRejectedWithOneLineAndNothingWritten) {
  const TempDir dir;
  const std::string plan = "plan " + kDemo + " --target bowl";
  const std::string p1 = dir.write("p1.yaml", "planner: RRTConect\n");
  expectRejected(dir, plan + " --planner " + p1, "p1.yaml: planner: unknown planner 'RRTConect'");
  const std::string p2 = dir.write("p2.yaml", "padding: -0.01\n");
  expectRejected(dir, plan + " --planner " + p2, "p2.yaml: padding:");
  const std::string p3 = dir.write("p3.yaml", "time_limit: -1\n");
  expectRejected(dir, plan + " --planner " + p3, "p3.yaml: time_limit:");
  const std::string p4 = dir.write("p4.yaml", "planer: PRM\n");
  expectRejected(dir, plan + " --planner " + p4, "p4.yaml");
  const std::string g = dir.write("g.yaml", "finger: {width: -0.02}\n");
  expectRejected(dir, plan + " --gripper " + g, "g.yaml: finger.width:");
  expectRejected(dir, "plan " + kDemo + " --target chips_cann", "--target");
  const std::string lonely = dir.write("lonely.yaml", "objects:\n  - class: bowl\n    pose: {position: [0, 0, 0.03], quaternion: [1, 0, 0, 0]}\n");
  expectRejected(dir, "plan " + lonely + " --target mug", "lonely.yaml: objects: no object of class 'mug'");
}

TEST(PlanCli, AMapOfAnotherResolutionIsPlannedOnAtItsOwn) {
  const TempDir dir;
  const fs::path perceived = dir.path() / "coarse", out = dir.path() / "plan";
  ASSERT_EQ(runPilepick("perceive " + kDemo + " --resolution 0.01 --out " + perceived.string(), dir).exit_code, 0);
  const CliResult r = runPilepick("plan --perception " + perceived.string() + " --target mug --out " + out.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(load(out / "plan.json")["occupancy_resolution"], 0.01);
}

}  // namespace
