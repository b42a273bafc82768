// pilepick decide and eval-decisions as a user runs them.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fixture_model.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "read_back.h"
#include "run_cli.h"

using namespace pilepick::testing;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string kDemo = sourcePath("datasets/scenes/demo.yaml");

// The candidate blocking pairs of the smoke piles, written by eval-decisions --pairs.
fs::path smokePairs(const TempDir& dir) {
  const fs::path piles = dir.path() / "piles";
  const CliResult r = runPilepick("eval-decisions --config " + sourcePath("configs/eval/smoke.yaml") + " --pairs --out " + piles.string(), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return piles / "blocking_pairs.csv";
}

std::vector<std::string> csvCells(const std::string& row) {
  std::vector<std::string> cells(1);
  for (const char c : row) {
    if (c == ',') cells.emplace_back();
    else cells.back().push_back(c);
  }
  return cells;
}

std::string csvRow(const std::vector<std::string>& cells) {
  std::string row;
  for (const auto& c : cells) row += (row.empty() ? "" : ",") + c;
  return row;
}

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
  // The judge's odds for every candidate: the cup, most likely right, before the bowl under it.
  const json& picks = d["likely_picks"];
  ASSERT_GE(picks.size(), 2u);
  EXPECT_EQ(picks[0]["segment"], d["next_action"]["grasp"]["segment"]);
  const auto bowl = std::find_if(picks.begin(), picks.end(), [](const json& p) { return p["class"] == "bowl"; });
  ASSERT_NE(bowl, picks.end());
  EXPECT_DOUBLE_EQ((*bowl)["useful"].get<double>(), 1.0);  // the target itself
  EXPECT_GT(picks[0]["free"].get<double>(), (*bowl)["free"].get<double>());
  // Without a pick ranker, how probably a pick is right is the product of the two.
  for (const auto& p : picks)
    EXPECT_NEAR(p["p_right"].get<double>(), p["free"].get<double>() * p["useful"].get<double>(), 1e-6) << p;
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

// The cup standing in the bowl scores under the usual score: looked for alone, its faint sign
// is what the robot goes for, and the evidence says at what score it showed.
TEST(DecideCli, ATargetTheNetworkMissesIsLookedForAgainAtALowerScore) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  const CliResult r = runPilepick("decide " + kDemo + " --segmenter net --target cup --out " + out.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json d = load(out / "decision.json");
  ASSERT_FALSE(d["evidence"].empty());
  const std::string said = d["evidence"][0];
  const std::string lead = "no cup detected at score >= 0.30; looked for alone, one shows at ";
  ASSERT_EQ(said.substr(0, lead.size()), lead);
  const double score = std::stod(said.substr(lead.size()));
  EXPECT_GE(score, 0.05);
  EXPECT_LT(score, 0.30);
  // Looked for alone, a fainter second sign of a cup shows too; the strongest is the one named.
  ASSERT_GE(d["target_instances"].size(), 1u);
  EXPECT_NEAR(d["target_instances"][0]["score"].get<double>(), score, 0.005);
  for (const auto& t : d["target_instances"]) EXPECT_LE(t["score"].get<double>(), score + 0.005);  // said to 2 places
  EXPECT_EQ(d["next_action"]["grasp"]["class"], "cup");
}

// Nothing in the demo pile looks like a spray bottle even when looked for alone: the robot
// sweeps, and says how far down it looked.
TEST(DecideCli, ATargetNotSeenEvenWhenLookedForAloneIsSweptFor) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  const CliResult r = runPilepick("decide " + kDemo + " --segmenter net --target spray_bottle --out " + out.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json d = load(out / "decision.json");
  EXPECT_EQ(d["next_action"]["kind"], "sweep");
  ASSERT_FALSE(d["evidence"].empty());
  EXPECT_EQ(d["evidence"][0], "no spray_bottle detected at score >= 0.30, nor when looked for alone down to 0.05");
}

TEST(DecideCli, APerceptionFolderGivesTheSameDecisionAsTheScene) {
  const TempDir dir;
  const fs::path perception = dir.path() / "perception";
  ASSERT_EQ(runPilepick("perceive " + kDemo + " --out " + perception.string(), dir).exit_code, 0);
  // The judge weighs who is in the way of whose grasps, and a grasp ignores its own
  // object's voxels: the folder's occupancy gets its segment labels back from the cloud and
  // the visible masks, so it weighs the same (without them the mug's evidence differs).
  for (const std::string target : {"bowl", "mug"}) {
    SCOPED_TRACE(target);
    const fs::path a = dir.path() / ("a-" + target), b = dir.path() / ("b-" + target);
    ASSERT_EQ(runPilepick("decide " + kDemo + " --target " + target + " --out " + a.string(), dir).exit_code, 0);
    const CliResult r = runPilepick("decide --perception " + perception.string() + " --target " + target + " --out " + b.string(), dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(load(a / "decision.json")["picking_order"], load(b / "decision.json")["picking_order"]);
    EXPECT_EQ(load(a / "decision.json")["next_object"], load(b / "decision.json")["next_object"]);
    EXPECT_EQ(load(a / "decision.json")["evidence"], load(b / "decision.json")["evidence"]);
  }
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
  int n = 0, correct = 0, no_grasp = 0;
  json first;
  for (std::string line; std::getline(lines, line); ++n) {
    const json pile = json::parse(line);
    EXPECT_FALSE(pile["target"].get<std::string>().empty());
    EXPECT_TRUE(pile["edges"].is_array());
    if (pile["found"].get<bool>()) {
      EXPECT_TRUE(pile["truth"]["target_blockers"].is_array());
    }
    correct += pile["correct"].get<bool>();
    no_grasp += pile["action"] == "none" && !pile["next_object"].is_null();
    // The named object is among the judge's candidates, and is right just when the pile is.
    if (!pile["next_object"].is_null()) {
      const json& picks = pile["likely_picks"];
      const auto named = std::find_if(picks.begin(), picks.end(),
                                      [&](const json& p) { return p["segment"] == pile["next_object"]["segment"]; });
      ASSERT_NE(named, picks.end()) << line;
      EXPECT_EQ((*named)["right"], pile["correct"]) << line;
    }
    if (n == 0) first = pile;
  }
  EXPECT_EQ(n, 4);
  EXPECT_DOUBLE_EQ(correct / 4.0, runs[0]["correct_object_to_pick"].get<double>());
  // A named object without a grasp is no action: counted apart, not hidden in the grasp rate.
  EXPECT_EQ(runs[0]["counts"]["no_grasp"].get<int>(), no_grasp);
  EXPECT_DOUBLE_EQ(runs[0]["no_grasp"].get<double>(), no_grasp / 4.0);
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

// A long run split at first_pile, in the config or by --first-pile and --piles, gives the
// piles, lines and pairs of the whole run.
TEST(EvalDecisionsCli, ARunInPartsDecidesEachPileAsTheWholeRunDoes) {
  const TempDir dir;
  const std::string common = "objects: 8\nseed: 5\nhidden_target_share: 0.25\nsegmenters: [oracle]\n";
  const std::string whole = dir.write("whole.yaml", "name: split\npiles: 3\n" + common);
  const std::string part = dir.write("part.yaml", "name: split\npiles: 2\nfirst_pile: 1\n" + common);
  auto linesOf = [&](const std::string& config, const std::string& name) {
    const fs::path out = dir.path() / name;
    const CliResult r = runPilepick("eval-decisions --config " + config + " --pairs --out " + out.string(), dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::vector<std::string> lines;
    for (const char* file : {"decisions_piles.jsonl", "blocking_pairs.csv"}) {
      std::ifstream in(out / file);
      for (std::string line; std::getline(in, line);) lines.push_back(line);
    }
    return lines;
  };
  const std::vector<std::string> all = linesOf(whole, "whole"), tail = linesOf(part, "part");
  std::vector<std::string> expected;
  for (const std::string& line : all) {
    const bool first_pile_line = line.rfind("{", 0) == 0 ? json::parse(line)["pile"] == 0 : line.rfind("oracle,0,", 0) == 0;
    if (!first_pile_line) expected.push_back(line);
  }
  ASSERT_LT(expected.size(), all.size());  // pile 0 had lines to leave out
  EXPECT_EQ(tail, expected);
  EXPECT_EQ(linesOf(whole + " --first-pile 1 --piles 2", "options"), expected);
}

TEST(EvalDecisionsCli, ABadFirstPileOrPilesIsRejectedWithOneLine) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  const std::string config = sourcePath("configs/eval/smoke.yaml");
  for (const std::string option : {"--first-pile -1", "--first-pile 1.5", "--first-pile x", "--first-pile 100001",
                                   "--piles -2", "--piles 0", "--piles 2.0", "--piles ''"}) {
    SCOPED_TRACE(option);
    const CliResult r = runPilepick("eval-decisions --config " + config + " " + option + " --out " + out.string(), dir);
    EXPECT_EQ(r.exit_code, 2);
    const std::string name = option.substr(0, option.find(' '));
    EXPECT_EQ(r.err.substr(0, name.size() + 27), name + ": must be a whole number in") << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

// A tilted camera sees the very piles a straight one does, from within the config's cone,
// aimed at the bin's centre; the saved piles keep that camera, so a replay decides alike.
TEST(EvalDecisionsCli, TiltedCamerasSeeTheSamePilesFromWithinTheCone) {
  const TempDir dir;
  const std::string common = "piles: 4\nobjects: 8\nseed: 5\nsegmenters: [oracle]\n";
  const std::string straight = dir.write("straight.yaml", "name: tilt\n" + common);
  const std::string tilted = dir.write("tilted.yaml", "name: tilt\ncamera_max_tilt_deg: 12\n" + common);
  auto run = [&](const std::string& config, const std::string& name, const std::string& extra) {
    const fs::path out = dir.path() / name;
    const CliResult r = runPilepick("eval-decisions --threads 1 --config " + config + extra + " --out " + out.string(), dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  };
  const fs::path flat = run(straight, "straight", " --scenes"), slant = run(tilted, "tilted", " --scenes");
  const pilepick::Catalog catalog = pilepick::Catalog::load(std::string(std::getenv("PILEPICK_DATA_DIR")) + "/configs/catalog.yaml");
  std::vector<double> tilts;
  for (const char* file : {"pile_000.yaml", "pile_001.yaml", "pile_002.yaml", "pile_003.yaml"}) {
    const pilepick::Scene a = pilepick::loadScene((flat / "piles" / file).string(), catalog);
    const pilepick::Scene b = pilepick::loadScene((slant / "piles" / file).string(), catalog);
    ASSERT_EQ(a.objects.size(), b.objects.size()) << file;
    for (std::size_t k = 0; k < a.objects.size(); ++k) {
      EXPECT_EQ(a.objects[k].class_name, b.objects[k].class_name);
      EXPECT_TRUE(a.objects[k].pose.isApprox(b.objects[k].pose, 1e-9)) << file << " object " << k;
    }
    auto tiltOf = [](const pilepick::CameraModel& c) {
      return std::acos(std::clamp(-c.pose.linear().col(2).z(), -1.0, 1.0)) * 180 / M_PI;
    };
    // Scene files hold 9 significant digits.
    EXPECT_NEAR(tiltOf(a.camera), 0, 1e-6) << file;
    tilts.push_back(tiltOf(b.camera));
    EXPECT_LE(tilts.back(), 12 + 1e-6) << file;
    const Eigen::Vector3d eye = b.camera.pose.translation(), axis = b.camera.pose.linear().col(2);
    EXPECT_NEAR(eye.norm(), a.camera.pose.translation().norm(), 1e-6) << file;
    EXPECT_LT((eye - eye.dot(axis) * axis).norm(), 1e-6) << file << ": not aimed at the bin's centre";
  }
  EXPECT_GT(*std::max_element(tilts.begin(), tilts.end()), 2.0);
  EXPECT_NE(tilts[0], tilts[1]);
  const fs::path replay = run(tilted, "replay", " --piles-from " + slant.string());
  EXPECT_EQ(readAll(replay / "decisions_piles.jsonl"), readAll(slant / "decisions_piles.jsonl"));
  EXPECT_NE(readAll(flat / "decisions_piles.jsonl"), readAll(slant / "decisions_piles.jsonl"));
  const std::string steep = dir.write("steep.yaml", "name: tilt\ncamera_max_tilt_deg: 60\n" + common);
  const CliResult bad = runPilepick("eval-decisions --config " + steep + " --out " + (dir.path() / "steep").string(), dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("camera_max_tilt_deg"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir.path() / "steep" / "decisions_eval.json"));
}

// The camera's noise block: the same piles, seen through noisy depth, each pile with its own
// noise seed; saved piles keep it, so a replay gives the same records.
TEST(EvalDecisionsCli, NoisyDepthSeesTheSamePilesThroughTheCamerasNoise) {
  const TempDir dir;
  const std::string common = "piles: 3\nobjects: 8\nseed: 5\nsegmenters: [oracle]\n";
  const std::string clean = dir.write("clean.yaml", "name: noise\n" + common);
  const std::string noisy = dir.write("noisy.yaml", "name: noise\nnoise: {axial_a: 0.002}\n" + common);
  auto run = [&](const std::string& config, const std::string& name, const std::string& extra) {
    const fs::path out = dir.path() / name;
    const CliResult r = runPilepick("eval-decisions --threads 1 --config " + config + extra + " --out " + out.string(), dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  };
  const fs::path a = run(clean, "clean", " --scenes"), b = run(noisy, "noisy", " --scenes");
  const pilepick::Catalog catalog = pilepick::Catalog::load(std::string(std::getenv("PILEPICK_DATA_DIR")) + "/configs/catalog.yaml");
  std::vector<unsigned> seeds;
  for (const char* file : {"pile_000.yaml", "pile_001.yaml", "pile_002.yaml"}) {
    const pilepick::Scene x = pilepick::loadScene((a / "piles" / file).string(), catalog);
    const pilepick::Scene y = pilepick::loadScene((b / "piles" / file).string(), catalog);
    ASSERT_EQ(x.objects.size(), y.objects.size()) << file;
    for (std::size_t k = 0; k < x.objects.size(); ++k) EXPECT_TRUE(x.objects[k].pose.isApprox(y.objects[k].pose, 1e-9));
    EXPECT_FALSE(x.camera.noise.enabled);
    EXPECT_TRUE(y.camera.noise.enabled);
    EXPECT_DOUBLE_EQ(y.camera.noise.axial_a, 0.002);
    seeds.push_back(y.camera.noise.seed);
  }
  EXPECT_NE(seeds[0], seeds[1]);
  EXPECT_NE(readAll(a / "decisions_piles.jsonl"), readAll(b / "decisions_piles.jsonl"));
  const fs::path replay = run(noisy, "replay", " --piles-from " + b.string());
  EXPECT_EQ(readAll(replay / "decisions_piles.jsonl"), readAll(b / "decisions_piles.jsonl"));
  // A dataset preset's mix is no eval key.
  const std::string mixed = dir.write("mixed.yaml", "name: noise\nnoise: {share: 0.5}\n" + common);
  const CliResult bad = runPilepick("eval-decisions --config " + mixed + " --out " + (dir.path() / "mixed").string(), dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("noise.share"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir.path() / "mixed"));
}

// Piles decided in parallel, the learned masks among them, give the bytes of one at a time.
TEST(EvalDecisionsCli, TheRecordsAreTheSameWhateverTheThreads) {
  const TempDir dir;
  const std::string config = dir.write("both.yaml", "name: both\npiles: 3\nobjects: 8\nseed: 5\nsegmenters: [net, oracle]\n");
  auto run = [&](int threads) {
    const fs::path out = dir.path() / ("t" + std::to_string(threads));
    const CliResult r = runPilepick("eval-decisions --threads " + std::to_string(threads) + " --config " + config +
                                        " --pairs --out " + out.string(),
                                    dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  };
  const fs::path one = run(1), two = run(2);
  for (const char* file : {"decisions_piles.jsonl", "blocking_pairs.csv", "decisions_eval.json"}) {
    const std::string sa = readAll(one / file), sb = readAll(two / file);
    EXPECT_FALSE(sa.empty()) << file;
    EXPECT_EQ(sa, sb) << file;
  }
}

// The ablations decide the net's detections with part of them replaced by the truth: the
// same detections first, then the objects the net missed, and no visible target is missed.
TEST(EvalDecisionsCli, TheNetsAblationsKeepItsDetectionsAndAddWhatItMissed) {
  const TempDir dir;
  const std::string config = dir.write(
      "ablation.yaml", "name: ablation\npiles: 2\nobjects: 12\nseed: 5\nsegmenters: [net, net+true-masks+missed]\n");
  const fs::path out = dir.path() / "out";
  const CliResult r = runPilepick("eval-decisions --threads 1 --config " + config + " --out " + out.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream lines(out / "decisions_piles.jsonl");
  std::map<std::string, std::vector<nlohmann::json>> by_segmenter;
  for (std::string line; std::getline(lines, line);) {
    const auto j = nlohmann::json::parse(line);
    by_segmenter[j["segmenter"].get<std::string>()].push_back(j);
  }
  ASSERT_EQ(by_segmenter["net"].size(), 2u);
  ASSERT_EQ(by_segmenter["net+true-masks+missed"].size(), 2u);
  int added = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto net = by_segmenter["net"][i]["segment_objects"].get<std::vector<int>>();
    const auto both = by_segmenter["net+true-masks+missed"][i]["segment_objects"].get<std::vector<int>>();
    ASSERT_GE(both.size(), net.size());
    EXPECT_TRUE(std::equal(net.begin(), net.end(), both.begin()));
    for (std::size_t k = net.size(); k < both.size(); ++k) {
      EXPECT_GE(both[k], 0);
      EXPECT_EQ(std::count(both.begin(), both.end(), both[k]), 1) << "object " << both[k] << " twice";
    }
    added += static_cast<int>(both.size() - net.size());
    if (by_segmenter["net"][i]["target_visible"].get<bool>()) {
      EXPECT_TRUE(by_segmenter["net+true-masks+missed"][i]["found"].get<bool>()) << "pile " << i;
    }
  }
  EXPECT_GT(added, 0) << "the net found every object of both piles: the test shows nothing";
}

TEST(EvalDecisionsCli, AnUnknownOrRepeatedSegmenterIsRejectedWithOneLine) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  for (const std::string list : {"[net, net+magic]", "[net, net]"}) {
    const std::string config = dir.write("bad.yaml", "name: bad\npiles: 1\nsegmenters: " + list + "\n");
    const CliResult r = runPilepick("eval-decisions --config " + config + " --out " + out.string(), dir);
    EXPECT_EQ(r.exit_code, 2) << list;
    EXPECT_NE(r.err.find("bad.yaml: segmenters"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << list;
  }
}

// Saved piles stand in for the simulation: the same records, byte for byte; a pile changed
// in its file is decided as it now is; a pile of another run is refused.
TEST(EvalDecisionsCli, SavedPilesGiveTheRecordsOfTheSimulatedOnes) {
  const TempDir dir;
  const std::string config =
      dir.write("saved.yaml", "name: saved\npiles: 2\nfirst_pile: 3\nobjects: 8\nseed: 5\nsegmenters: [oracle]\n");
  auto run = [&](const std::string& name, const std::string& extra) {
    const fs::path out = dir.path() / name;
    const CliResult r = runPilepick("eval-decisions --config " + config + " --pairs --out " + out.string() + extra, dir);
    return std::make_pair(out, r);
  };
  const auto [first, r1] = run("first", " --scenes");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  ASSERT_TRUE(fs::exists(first / "piles" / "pile_003.yaml"));  // named by the pile's index
  ASSERT_TRUE(fs::exists(first / "piles" / "pile_004.yaml"));
  const auto [again, r2] = run("again", " --scenes --piles-from " + first.string());
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  for (const char* file : {"decisions_piles.jsonl", "blocking_pairs.csv", "decisions_eval.json", "piles/pile_004.yaml"}) {
    EXPECT_FALSE(readAll(first / file).empty()) << file;
    EXPECT_EQ(readAll(first / file), readAll(again / file)) << file;
  }
  // Pile 4 without its last object: the run decides that pile, not a dropped one.
  std::string text = readAll(first / "piles" / "pile_004.yaml");
  text.erase(text.rfind("  - class:"));
  std::ofstream(first / "piles" / "pile_004.yaml", std::ios::binary) << text;
  const auto [changed, r3] = run("changed", " --piles-from " + first.string());
  ASSERT_EQ(r3.exit_code, 0) << r3.err;
  std::ifstream lines(changed / "decisions_piles.jsonl");
  std::vector<json> piles;
  for (std::string line; std::getline(lines, line);) piles.push_back(json::parse(line));
  ASSERT_EQ(piles.size(), 2u);
  EXPECT_EQ(piles[0]["truth"]["object_classes"].size(), 8u);
  EXPECT_EQ(piles[1]["truth"]["object_classes"].size(), 7u);
  // The same seed with other classes: a pile of another config.
  const std::string sponges = dir.write("sponges.yaml", "name: saved\npiles: 2\nfirst_pile: 3\nobjects: 8\nseed: 5\n"
                                                      "classes: [sponge]\nsegmenters: [oracle]\n");
  const CliResult r6 = runPilepick("eval-decisions --threads 1 --config " + sponges + " --piles-from " + first.string() +
                                       " --out " + (dir.path() / "sponges").string(),
                                   dir);
  EXPECT_EQ(r6.exit_code, 2);
  EXPECT_NE(r6.err.find("pile_003.yaml: objects["), std::string::npos) << r6.err;
  EXPECT_NE(r6.err.find("is not among the classes pile 3 of saved draws"), std::string::npos) << r6.err;
  EXPECT_FALSE(fs::exists(dir.path() / "sponges"));
  // Another run's pile, or none: one line naming the file, nothing written.
  std::string other = readAll(first / "piles" / "pile_003.yaml");
  other.replace(0, other.find('\n'), "seed: 12345");
  std::ofstream(first / "piles" / "pile_003.yaml", std::ios::binary) << other;
  const auto [refused, r4] = run("refused", " --piles-from " + first.string());
  EXPECT_EQ(r4.exit_code, 2);
  EXPECT_NE(r4.err.find("pile_003.yaml: seed: 12345, but pile 3 of saved has seed"), std::string::npos) << r4.err;
  EXPECT_EQ(r4.err.find('\n'), r4.err.size() - 1) << r4.err;
  EXPECT_FALSE(fs::exists(refused));
  fs::remove(first / "piles" / "pile_003.yaml");
  const auto [missing, r5] = run("missing", " --piles-from " + first.string());
  EXPECT_EQ(r5.exit_code, 2);
  EXPECT_NE(r5.err.find("pile_003.yaml: missing: pile 3 of saved was not saved there"), std::string::npos) << r5.err;
  EXPECT_FALSE(fs::exists(missing));
}

// Another network or judge on the same piles, from the command line: what a new model is
// scored with before a config names it.
TEST(EvalDecisionsCli, TheModelAndTheJudgesCanBeSwappedFromTheCommandLine) {
  const TempDir dir;
  const std::string judged = dir.write("judged.yaml", "name: swap\npiles: 1\nobjects: 8\nseed: 5\nsegmenters: [oracle]\n"
                                                      "blocking_models: {oracle: datasets/models/blocking-oracle.json}\n");
  auto run = [&](const std::string& config, const std::string& name, const std::string& extra) {
    const fs::path out = dir.path() / name;
    const CliResult r = runPilepick("eval-decisions --threads 1 --config " + config + " --out " + out.string() + extra, dir);
    return std::make_pair(out, r);
  };
  auto learned = [](const fs::path& out) {
    std::ifstream in(out / "decisions_piles.jsonl");
    std::string line;
    std::getline(in, line);
    return line.find("free with probability") != std::string::npos;
  };
  const auto [first, r1] = run(judged, "first", " --scenes");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  EXPECT_TRUE(learned(first));
  // The same judge from elsewhere decides the same; "none" leaves the thresholds.
  const fs::path copy = dir.path() / "judge.json";
  fs::copy_file(sourcePath("datasets/models/blocking-oracle.json"), copy);
  const auto [same, r2] = run(judged, "same", " --piles-from " + first.string() + " --blocking-model oracle=" + copy.string());
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_EQ(readAll(first / "decisions_piles.jsonl"), readAll(same / "decisions_piles.jsonl"));
  const auto [rules, r3] = run(judged, "rules", " --piles-from " + first.string() + " --blocking-model oracle=none");
  ASSERT_EQ(r3.exit_code, 0) << r3.err;
  EXPECT_FALSE(learned(rules));

  // A model the config cannot load, replaced by the committed one.
  const std::string lost = dir.write("lost.yaml", "name: swap\npiles: 1\nobjects: 8\nseed: 5\nsegmenters: [net]\n"
                                                  "model: datasets/models/no-such-model.pt\n");
  const auto [without, r4] = run(lost, "without", " --piles-from " + first.string());
  EXPECT_EQ(r4.exit_code, 2);
  EXPECT_NE(r4.err.find("no-such-model.pt: no such model file"), std::string::npos) << r4.err;
  EXPECT_FALSE(fs::exists(without));
  const std::string model = fixtureModel();
  const auto [with, r5] = run(lost, "with", " --piles-from " + first.string() + " --model " + model);
  ASSERT_EQ(r5.exit_code, 0) << r5.err;
  EXPECT_NE(readAll(with / "decisions_piles.jsonl").find("\"segmenter\":\"net\""), std::string::npos);
  // An ensemble of the model with itself averages to the model: the same records.
  const auto [twice, r6] = run(lost, "twice", " --piles-from " + first.string() + " --model " + model + "," + model);
  ASSERT_EQ(r6.exit_code, 0) << r6.err;
  EXPECT_EQ(readAll(twice / "decisions_piles.jsonl"), readAll(with / "decisions_piles.jsonl"));

  // Bad overrides: one line naming the option, nothing written.
  const std::vector<std::pair<std::string, std::string>> bad = {
      {" --blocking-model net=none", "--blocking-model: net: the config"},
      {" --blocking-model oracle", "'oracle' is not SEGMENTER=FILE"},
      {" --blocking-model oracle=" + (dir.path() / "missing.json").string(), "--blocking-model: oracle: file '"},
      {" --model " + (dir.path() / "missing.pt").string(), "--model: file '"},
      {" --model " + model + "," + (dir.path() / "second.pt").string(), "second.pt' does not exist"}};
  for (const auto& [extra, message] : bad) {
    const auto [out, r] = run(judged, "bad", " --piles-from " + first.string() + extra);
    EXPECT_EQ(r.exit_code, 2) << extra;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << extra;
  }
}

// Jaws of 80 mm span no cereal box lying flat: a hand without a suction cup names one and
// has no action. Such piles are counted apart, since the valid-grasp rate counts only piles
// that grasp. The reference hand's cup takes them.
TEST(EvalDecisionsCli, ANamedObjectWithoutAGraspIsCountedApart) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  const std::string jaws = dir.write("jaws.yaml", "max_opening: 0.08\n");
  const std::string piles = "name: wide\npiles: 2\nobjects: 3\nclasses: [cereal_box]\nseed: 5\nsegmenters: [oracle]\n";
  const std::string config = dir.write("wide.yaml", piles + "gripper: " + jaws + "\n");
  const CliResult r = runPilepick("eval-decisions --config " + config + " --out " + out.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json runs = load(out / "decisions_eval.json");
  ASSERT_EQ(runs.size(), 1u);
  std::ifstream lines(out / "decisions_piles.jsonl");
  int no_action = 0;
  for (std::string line; std::getline(lines, line);) {
    const json pile = json::parse(line);
    no_action += pile["action"] == "none" && !pile["next_object"].is_null();
  }
  EXPECT_EQ(no_action, 2);
  EXPECT_EQ(runs[0]["counts"]["no_grasp"].get<int>(), no_action);
  EXPECT_EQ(runs[0]["counts"]["grasps"].get<int>(), 0);
  EXPECT_DOUBLE_EQ(runs[0]["no_grasp"].get<double>(), 1.0);
  const std::string table = readAll(out / "decisions_eval.md");
  EXPECT_NE(table.find("| named object without a grasp (no action) | 100.0 % (2/2) |"), std::string::npos) << table;

  const fs::path with_cup = dir.path() / "cup";
  const CliResult c = runPilepick("eval-decisions --config " + dir.write("cup.yaml", piles) + " --out " + with_cup.string(), dir);
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const json cup = load(with_cup / "decisions_eval.json");
  EXPECT_EQ(cup[0]["counts"]["no_grasp"].get<int>(), 0);
  EXPECT_EQ(cup[0]["counts"]["grasps"].get<int>(), 2);
  std::ifstream cup_lines(with_cup / "decisions_piles.jsonl");
  int suction = 0;
  for (std::string line; std::getline(cup_lines, line);) suction += json::parse(line)["tool"] == "suction";
  EXPECT_EQ(suction, 2);
}

TEST(EvalDecisionsCli, AThresholdOutOfRangeIsRejectedWithOneLine) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  for (const std::string key :
       {"mask_threshold: 1.5", "seen_threshold: 0", "wanted_score: -0.1", "second_look_below: 1.5", "on_target_score: 1.5",
        "mask_reach_px: 51"}) {
    const std::string config = dir.write("bad.yaml", "name: bad\npiles: 1\nsegmenters: [net]\n" + key + "\n");
    const CliResult r = runPilepick("eval-decisions --config " + config + " --out " + out.string(), dir);
    EXPECT_EQ(r.exit_code, 2) << key;
    EXPECT_NE(r.err.find("bad.yaml: " + key.substr(0, key.find(':')) + ": must be in"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << key;
  }
}

// The learned blocking judge, end to end: pairs from simulated piles, a fit, a run with it.
TEST(TrainBlockingCli, PairsFromPilesTrainAJudgeTheDecisionsThenUse) {
  const TempDir dir;
  const fs::path pairs = smokePairs(dir);
  ASSERT_TRUE(fs::exists(pairs));
  std::ifstream table(pairs);
  std::string header, row;
  ASSERT_TRUE(std::getline(table, header));
  EXPECT_EQ(header.rfind("segmenter,pile,blocker,blocked,blocker_object,blocked_object,blocks,occlusion,", 0), 0u) << header;
  int rows = 0, blocking = 0;
  while (std::getline(table, row)) {
    const std::vector<std::string> cells = csvCells(row);
    ASSERT_EQ(cells[0], "oracle");
    ++rows;
    blocking += cells[6] == "1";
  }
  EXPECT_GT(blocking, 0);
  EXPECT_LT(blocking, rows);
  EXPECT_GT(rows, 20);

  const fs::path model = dir.path() / "judge.json";
  CliResult r = runPilepick("train-blocking --pairs " + pairs.string() +
                                " --segmenter oracle --iterations 300 --members 2 --out " + model.string(),
                            dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("pairs"), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(model));
  {
    std::ifstream in(model);
    const json saved = json::parse(in);
    EXPECT_EQ(saved["format"], "pilepick blocking model 2");
    EXPECT_EQ(saved["members"].size(), 2u);
  }

  // The same piles decided with the judge: each grasp says how probably it is right, and
  // each edge that it was learned.
  const std::string config = dir.write("judged.yaml", "name: judged\npiles: 4\nobjects: 8\nseed: 5\nhidden_target_share: 0.25\n"
                                                      "segmenters: [oracle]\nblocking_models: {oracle: " + model.string() + "}\n");
  const fs::path judged = dir.path() / "judged";
  r = runPilepick("eval-decisions --config " + config + " --out " + judged.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream lines(judged / "decisions_piles.jsonl");
  int grasps = 0;
  for (std::string line; std::getline(lines, line);) {
    const json pile = json::parse(line);
    if (pile["action"] == "grasp") {
      ++grasps;
      EXPECT_NE(pile["reason"].get<std::string>().find("with probability"), std::string::npos) << pile["reason"];
    }
    for (const auto& e : pile["edges"])
      EXPECT_NE(e["evidence"].get<std::string>().find("[learned: blocks with probability"), std::string::npos) << e["evidence"];
  }
  EXPECT_GT(grasps, 0);
  // decide takes the same judge.
  r = runPilepick("decide " + kDemo + " --target bowl --blocking-model " + model.string() + " --out " + (dir.path() / "d").string(), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// Boosted trees instead of perceptrons: saved in their own format, scored on pairs held out,
// and taken by decide as any judge.
TEST(TrainBlockingCli, BoostedTreesAreAJudgeToo) {
  const TempDir dir;
  const fs::path pairs = smokePairs(dir);
  ASSERT_TRUE(fs::exists(pairs));
  const fs::path model = dir.path() / "trees.json";
  CliResult r = runPilepick("train-blocking --pairs " + pairs.string() + " --segmenter oracle --trees 30 --depth 3 --held-out " +
                                pairs.string() + " --useful-exponent 1 --out " + model.string(),
                            dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Held out here are the training pairs themselves: both losses must be the same number.
  const std::size_t own = r.out.find(", log loss "), held = r.out.find("held-out pairs: log loss ");
  ASSERT_NE(own, std::string::npos) << r.out;
  ASSERT_NE(held, std::string::npos) << r.out;
  EXPECT_EQ(r.out.substr(own + 11, 6), r.out.substr(held + 25, 6)) << r.out;
  const json saved = load(model);
  EXPECT_EQ(saved["format"], "pilepick blocking model 3");
  EXPECT_EQ(saved["trees"].size(), 30u);
  EXPECT_FALSE(saved.contains("members"));
  EXPECT_EQ(saved["useful_exponent"], 1.0);
  r = runPilepick("decide " + kDemo + " --target bowl --blocking-model " + model.string() + " --out " + (dir.path() / "d").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string decision = load(dir.path() / "d" / "decision.json").dump();
  EXPECT_NE(decision.find("with probability"), std::string::npos);
  // The judge's own exponent ranks the picks; a judge without one keeps the root.
  EXPECT_NE(decision.find("the latter ^ 1.00"), std::string::npos) << decision;
  r = runPilepick("decide " + kDemo + " --target bowl --out " + (dir.path() / "root").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(load(dir.path() / "root" / "decision.json").dump().find("the latter ^ 0.50"), std::string::npos);

  // A tree whose split sends a row back to its root.
  const std::string loop = R"({"format": "pilepick blocking model 3", "feature_schema": 1, "features": ["occlusion"], "mean": [0], "scale": [1],
    "base": 0, "trees": [[[0, 0.5, 0, 2], [1], [-1]]]})";
  const fs::path out = dir.path() / "bad";
  r = runPilepick("decide " + kDemo + " --target bowl --blocking-model " + dir.write("loop.json", loop) + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("loop.json: trees: "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
  json negative = saved;
  negative["useful_exponent"] = -1;
  r = runPilepick("decide " + kDemo + " --target bowl --blocking-model " + dir.write("negative.json", negative.dump()) + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("negative.json: useful_exponent: must be in (0, 4]"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// --min-score learns from the pairs of confident segments alone: the same judge, to the
// byte, as one fitted on a table that holds only those pairs.
TEST(TrainBlockingCli, MinScoreLearnsFromThePairsOfConfidentSegmentsOnly) {
  const TempDir dir;
  const fs::path pairs = smokePairs(dir);
  ASSERT_TRUE(fs::exists(pairs));
  std::ifstream table(pairs);
  std::string header;
  ASSERT_TRUE(std::getline(table, header));
  const std::vector<std::string> names = csvCells(header);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const std::size_t blocker = column("blocker_score"), blocked = column("blocked_score");
  ASSERT_LT(blocked, names.size());
  // Some pairs get a doubtful blocker, others a doubtful blocked segment.
  std::string scored = header + "\n", confident = header + "\n", doubtful = header + "\n";
  int rows = 0, kept = 0;
  for (std::string row; std::getline(table, row); ++rows) {
    std::vector<std::string> cells = csvCells(row);
    if (rows % 2 == 1) cells[blocker] = "0.4";
    if (rows % 3 == 1) cells[blocked] = "0.45";
    scored += csvRow(cells) + "\n";
    cells[blocker] = "0.4";
    doubtful += csvRow(cells) + "\n";
    if (rows % 2 == 0 && rows % 3 != 1) {
      confident += row + "\n";
      ++kept;
    }
  }
  ASSERT_GT(kept, 10);
  const std::string fit = "train-blocking --segmenter oracle --trees 20 --depth 3 --pairs ";
  const fs::path filtered = dir.path() / "filtered.json", reference = dir.path() / "reference.json";
  CliResult r = runPilepick(fit + dir.write("scored.csv", scored) + " --min-score 0.5 --out " + filtered.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("trained on " + std::to_string(kept) + " pairs,", 0), 0u) << r.out;
  r = runPilepick(fit + dir.write("confident.csv", confident) + " --out " + reference.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(load(filtered), load(reference));
  r = runPilepick(fit + (dir.path() / "scored.csv").string() + " --out " + reference.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("trained on " + std::to_string(rows) + " pairs,", 0), 0u) << r.out;

  // Nothing left to learn from.
  const fs::path none = dir.path() / "none.json";
  r = runPilepick(fit + dir.write("doubtful.csv", doubtful) + " --min-score 0.5 --out " + none.string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("doubtful.csv: segmenter: no pair of segmenter 'oracle' in the tables whose segments both score 0.5 or more"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_FALSE(fs::exists(none));
}

TEST(TrainBlockingCli, BadTablesAndModelsAreRejectedWithOneLine) {
  const TempDir dir;
  const fs::path pairs = smokePairs(dir);
  ASSERT_TRUE(fs::exists(pairs));
  const std::string csv = readAll(pairs);
  const fs::path model = dir.path() / "m.json";
  auto train = [&](const std::string& table) {
    return runPilepick("train-blocking --segmenter oracle --iterations 10 --pairs " + table + " --out " + model.string(), dir);
  };
  auto rejects = [&](const CliResult& r, const std::string& what) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_FALSE(fs::exists(model));
  };
  // Truncated in the middle of its third row.
  const std::size_t third = csv.find('\n', csv.find('\n', csv.find('\n') + 1) + 1);
  rejects(train(dir.write("cut.csv", csv.substr(0, third + 20))), "cut.csv: line 4:");
  rejects(train(dir.write("empty.csv", "")), "empty.csv: line 1: empty");
  rejects(train(dir.write("other.csv", "a,b,c\n1,2,3\n")), "other.csv: line 1: another header");
  // A NaN among the features.
  const std::size_t row = csv.find('\n') + 1;
  std::string nan = csv;
  const std::size_t end = nan.find('\n', row), last = nan.rfind(',', end) + 1;
  nan.replace(last, end - last, "nan");
  rejects(train(dir.write("nan.csv", nan)), "nan.csv: line 2: fitted_blocked_near_mm: 'nan' is not a finite number");
  rejects(runPilepick("train-blocking --segmenter net --pairs " + pairs.string() + " --out " + model.string(), dir),
          "no pair of segmenter 'net'");

  // A model file that is not one.
  const fs::path out = dir.path() / "d";
  CliResult r = runPilepick("decide " + kDemo + " --target bowl --blocking-model " + dir.write("bad.json", "{\"format\": 3}") + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.json: format"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // A model that takes a feature nobody computes.
  const std::string unknown = R"({"format": "pilepick blocking model 1", "feature_schema": 1, "features": ["occlusion", "x_ray"], "hidden": 0,
    "mean": [0, 0], "scale": [1, 1], "w1": [], "b1": [], "w2": [1, 1], "b2": 0})";
  r = runPilepick("decide " + kDemo + " --target bowl --blocking-model " + dir.write("unknown.json", unknown) + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown.json: features: takes x_ray"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // A judge of two perceptrons whose second has too few weights.
  const std::string short_member = R"({"format": "pilepick blocking model 2", "feature_schema": 1, "features": ["occlusion", "depth_gap"],
    "mean": [0, 0], "scale": [1, 1], "members": [{"hidden": 0, "w1": [], "b1": [], "w2": [1, 1], "b2": 0},
    {"hidden": 0, "w1": [], "b1": [], "w2": [1], "b2": 0}]})";
  r = runPilepick("decide " + kDemo + " --target bowl --blocking-model " + dir.write("short.json", short_member) + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("short.json: members[1].w2: expected a list of 2 numbers"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// A judge says what its features meant when it was trained: one of another feature schema,
// or one that does not say, is refused rather than misread.
TEST(TrainBlockingCli, AJudgeOfAnotherFeatureSchemaIsRejectedWithOneLine) {
  const TempDir dir;
  const json judge = load(sourcePath("datasets/models/blocking-net.json"));
  ASSERT_EQ(judge["feature_schema"], 1);
  ASSERT_EQ(judge["pick_ranker"]["feature_schema"], 1);
  const fs::path out = dir.path() / "d";
  auto rejects = [&](const json& j, const std::string& name, const std::string& what) {
    const CliResult r = runPilepick("decide " + kDemo + " --target bowl --blocking-model " + dir.write(name, j.dump()) +
                                        " --out " + out.string(),
                                    dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(name + ": " + what), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_FALSE(fs::exists(out));
  };
  json newer = judge;
  newer["feature_schema"] = 2;
  rejects(newer, "newer.json", "feature_schema: 2, but this pilepick computes the pair features of schema 1; train it again");
  json unsaid = judge;
  unsaid.erase("feature_schema");
  rejects(unsaid, "unsaid.json", "feature_schema: missing");
  json text = judge;
  text["feature_schema"] = "1";
  rejects(text, "text.json", "feature_schema: must be an integer");
  json ranker = judge;
  ranker["pick_ranker"]["feature_schema"] = 0;
  rejects(ranker, "ranker.json", "pick_ranker.feature_schema: 0, but this pilepick computes the pick features of schema 1");
  // The committed judge itself decides.
  const CliResult r = runPilepick("decide " + kDemo + " --target bowl --blocking-model " + dir.write("same.json", judge.dump()) +
                                      " --out " + out.string(),
                                  dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// The candidate picks of records train a pick ranker, which travels in the judge's file and
// then orders the picks of every decision made with that judge.
TEST(TrainPicksCli, RecordsTrainARankerThatTheJudgeCarriesIntoTheDecisions) {
  const TempDir dir;
  const fs::path piles = dir.path() / "piles";
  CliResult r = runPilepick("eval-decisions --config " + sourcePath("configs/eval/smoke.yaml") + " --out " + piles.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path records = piles / "decisions_piles.jsonl", judge = dir.path() / "ranked.json";
  const std::string judge_in = sourcePath("datasets/models/blocking-oracle.json");
  r = runPilepick("train-picks --segmenter oracle --records " + records.string() + " --judge " + judge_in + " --out " + judge.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("candidate picks of 4 piles"), std::string::npos) << r.out;
  const json saved = load(judge), original = load(judge_in);
  ASSERT_TRUE(saved.contains("pick_ranker"));
  EXPECT_EQ(saved["pick_ranker"]["hidden"], 0);
  EXPECT_EQ(saved["pick_ranker"]["feature_schema"], 1);
  EXPECT_EQ(saved["pick_ranker"]["features"].size(), saved["pick_ranker"]["w2"].size());
  json without = saved;
  without.erase("pick_ranker");
  EXPECT_EQ(without, original);  // the judge itself is untouched
  r = runPilepick("decide " + kDemo + " --target bowl --blocking-model " + judge.string() + " --out " + (dir.path() / "d").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json ranked = load(dir.path() / "d" / "decision.json");
  EXPECT_NE(ranked.dump().find("then P right by the judge's pick ranker"), std::string::npos);
  // The ranker's probability orders the picks.
  for (std::size_t k = 1; k < ranked["likely_picks"].size(); ++k)
    EXPECT_GE(ranked["likely_picks"][k - 1]["p_right"].get<double>(), ranked["likely_picks"][k]["p_right"].get<double>());

  // Records that cannot train one, and a ranker that takes what nobody computes.
  std::ifstream in(records);
  std::string first;
  ASSERT_TRUE(std::getline(in, first));
  json pile = json::parse(first);
  ASSERT_FALSE(pile["likely_picks"].empty());
  pile["likely_picks"][0]["features"].erase(0);
  const fs::path out = dir.path() / "bad.json";
  auto rejects = [&](const std::string& records_file, const std::string& what) {
    const CliResult bad = runPilepick("train-picks --segmenter oracle --records " + records_file + " --judge " + judge_in + " --out " + out.string(), dir);
    EXPECT_EQ(bad.exit_code, 2) << bad.err;
    EXPECT_NE(bad.err.find(what), std::string::npos) << bad.err;
    EXPECT_EQ(bad.err.find('\n'), bad.err.size() - 1) << bad.err;
    EXPECT_FALSE(fs::exists(out));
  };
  rejects(dir.write("short.jsonl", pile.dump() + "\n"), "short.jsonl: line 1: likely_picks[0] does not hold the");
  rejects(dir.write("cut.jsonl", first.substr(0, first.size() / 2) + "\n"), "cut.jsonl: line 1: not JSON");
  rejects(dir.write("empty.jsonl", ""), "empty.jsonl: likely_picks: no candidate pick of the segmenter oracle");
  json unknown = saved;
  unknown["pick_ranker"]["features"][0] = "x_ray";
  r = runPilepick("decide " + kDemo + " --target bowl --blocking-model " + dir.write("unknown.json", unknown.dump()) + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown.json: pick_ranker.features: takes x_ray, a pick feature"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}
