#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pilepick/core/rle.h"
#include "run_cli.h"

using namespace pilepick::testing;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// The smoke dataset, made once for the suite.
const fs::path& smoke() {
  static TempDir dir;
  static const fs::path out = [] {
    const fs::path p = dir.path() / "smoke";
    const CliResult r = runPilepick("dataset generate --quiet --config " + sourcePath("configs/datagen/smoke.yaml") +
                                        " --out " + p.string(), dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return p;
  }();
  return out;
}

// Predictions that copy the ground truth: every annotation as a detection of score 0.9.
json perfectPredictions() {
  std::ifstream in(smoke() / "coco_train.json");
  const json gt = json::parse(in);
  json pred = json::array();
  for (const auto& a : gt["annotations"])
    pred.push_back({{"image_id", a["image_id"]}, {"category_id", a["category_id"]}, {"score", 0.9}, {"segmentation", a["segmentation"]}});
  return pred;
}

}  // namespace

TEST(EvalCli, GroundTruthAsPredictionsScoresPerfectly) {
  TempDir dir;
  const std::string pred = dir.write("pred.json", perfectPredictions().dump());
  const CliResult r = runPilepick("eval --pred " + pred + " --gt " + (smoke() / "coco_train.json").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir.path() / "eval.json");
  const json report = json::parse(in);
  EXPECT_EQ(report["segmentation_accuracy"], 1.0);
  EXPECT_EQ(report["classification_accuracy"], 1.0);
  EXPECT_EQ(report["recall"], 1.0);
  EXPECT_DOUBLE_EQ(report["mask_ap"].get<double>(), 1.0);
  EXPECT_NE(r.out.find("| segmentation accuracy"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir.path() / "eval.md"));
}

// Scored against the visible truth, a prediction's own visible mask stands for it: the
// true full and visible masks together score perfectly, the full masks alone do not.
TEST(EvalCli, AgainstVisibleMasksAPredictionsOwnVisibleMaskIsScored) {
  TempDir dir;
  std::ifstream in(smoke() / "coco_train.json");
  const json gt = json::parse(in);
  json with = perfectPredictions();
  for (std::size_t i = 0; i < with.size(); ++i) with[i]["visible_mask"] = gt["annotations"][i]["visible_mask"];
  auto ap = [&](const json& pred) {
    const CliResult r = runPilepick("eval --annotation visible --pred " + dir.write("pred.json", pred.dump()) + " --gt " +
                                        (smoke() / "coco_train.json").string(), dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream report(dir.path() / "eval.json");
    return json::parse(report)["mask_ap"].get<double>();
  };
  EXPECT_DOUBLE_EQ(ap(with), 1.0);
  EXPECT_LT(ap(perfectPredictions()), 0.98);  // smoke piles hide little
}

TEST(EvalCli, MismatchedOrTruncatedPredictionsAreBadInput) {
  TempDir dir;
  const std::string gt = (smoke() / "coco_train.json").string();
  json wrong_id = perfectPredictions();
  wrong_id[1]["image_id"] = 999;
  CliResult r = runPilepick("eval --pred " + dir.write("a.json", wrong_id.dump()) + " --gt " + gt, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("a.json: [1].image_id: 999 is not an image of"), std::string::npos) << r.err;
  json wrong_size = perfectPredictions();
  wrong_size[0]["segmentation"] = {{"size", {10, 10}}, {"counts", pilepick::rleCountsToString({100})}};
  r = runPilepick("eval --pred " + dir.write("b.json", wrong_size.dump()) + " --gt " + gt, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("b.json: [0].segmentation.size: mask is 10x10, the image 480x640"), std::string::npos) << r.err;
  const std::string text = perfectPredictions().dump();
  r = runPilepick("eval --pred " + dir.write("c.json", text.substr(0, text.size() / 2)) + " --gt " + gt, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("c.json: byte"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "eval.json"));
}

TEST(EvalCli, ABopFolderWithoutACocoFileIsSegmentedAndScoredAsItsCocoFile) {
  TempDir dir;
  // The smoke dataset as a real BOP dataset comes: scene folders, no coco_*.json.
  const fs::path bop = dir.path() / "bop";
  fs::create_directories(bop);
  fs::copy(smoke() / "train", bop / "train", fs::copy_options::recursive);
  fs::copy_file(smoke() / "dataset_info.json", bop / "dataset_info.json");
  const auto score = [&](const std::string& input, const std::string& gt, const std::string& name) {
    const fs::path out = dir.path() / name;
    const CliResult s = runPilepick("segment " + input + " --out " + out.string(), dir);
    EXPECT_EQ(s.exit_code, 0) << s.err;
    const CliResult e = runPilepick("eval --pred " + (out / "predictions.json").string() + " --gt " + gt, dir);
    EXPECT_EQ(e.exit_code, 0) << e.err;
    std::ifstream in(out / "eval.json");
    return json::parse(in);
  };
  const json coco = score(smoke().string(), (smoke() / "coco_train.json").string(), "coco");
  const json from_bop = score((bop / "train").string(), (bop / "train").string(), "from_bop");
  for (const char* key : {"segmentation_accuracy", "classification_accuracy", "recall", "mask_ap", "ground_truth_objects", "detected_objects", "images"})
    EXPECT_EQ(from_bop[key], coco[key]) << key;
  // Neither a COCO file nor scene folders: one line.
  const CliResult r = runPilepick("eval --pred " + (dir.path() / "coco" / "predictions.json").string() + " --gt " + dir.path().string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no BOP scene folders"), std::string::npos) << r.err;
}

TEST(SegmentCli, WrongModelFileIsBadInput) {
  TempDir dir;
  const CliResult r = runPilepick("segment " + sourcePath("datasets/scenes/demo.yaml") + " --model " +
                                      dir.write("m.pt", "no model") + " --out " + (dir.path() / "o").string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("m.pt: not a pilepick model file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "o"));
}

TEST(SegmentCli, CommittedModelSegmentsTheDemoScene) {
  TempDir dir;
  const CliResult r = runPilepick("segment " + sourcePath("datasets/scenes/demo.yaml") + " --out " + (dir.path() / "o").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir.path() / "o" / "predictions.json");
  const json pred = json::parse(in);
  EXPECT_GE(pred.size(), 8u);  // most of the demo's 11 visible objects
  EXPECT_TRUE(fs::exists(dir.path() / "o" / "overlays" / "0.png"));
}

// A training config may list several COCO files: their images are trained on as one set.
TEST(TrainCli, ListedDatasetsAreTrainedOnTogether) {
  TempDir dir;
  const std::string coco = (smoke() / "coco_train.json").string();
  const std::string model = (dir.path() / "m.pt").string();
  auto config = [&](const std::string& dataset) {
    return dir.write("t.yaml", "name: t\ndataset: " + dataset +
                                   "\ninput_size: [64, 48]\nwidth: 8\nepochs: 1\nbatch: 2\nseed: 1\nmodel: " + model + "\n");
  };
  auto images = [&] {
    std::ifstream log(model + ".log");
    std::string first;
    std::getline(log, first);
    const auto at = first.find(": ");
    return at == std::string::npos ? -1 : std::stoi(first.substr(at + 2));
  };
  ASSERT_EQ(runPilepick("train --threads 1 --config " + config(coco), dir).exit_code, 0);
  const int one = images();
  ASSERT_GT(one, 0);
  const CliResult two = runPilepick("train --threads 1 --config " + config("[" + coco + ", " + coco + "]"), dir);
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(images(), 2 * one);

  fs::remove(model);
  const CliResult missing = runPilepick("train --config " + config("[" + coco + ", " + (dir.path() / "none.json").string() + "]"), dir);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("none.json"), std::string::npos) << missing.err;
  const CliResult empty = runPilepick("train --config " + config("[]"), dir);
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find("t.yaml: dataset: must name at least one COCO-amodal file"), std::string::npos) << empty.err;
  EXPECT_FALSE(fs::exists(model));
}

// The occluded pixels' weight reaches the trainer with the owners of the seen pixels (it
// refuses samples without them) and the log says so; a weight under 1 is bad input.
TEST(TrainCli, TheOccludedMaskWeightTrainsFromTheDatasetsVisibleMasks) {
  TempDir dir;
  const std::string model = (dir.path() / "m.pt").string();
  auto config = [&](const std::string& weight) {
    return dir.write("t.yaml", "name: t\ndataset: " + (smoke() / "coco_train.json").string() +
                                   "\ninput_size: [64, 48]\nwidth: 8\nepochs: 1\nbatch: 2\nseed: 1\nmask_occluded_weight: " +
                                   weight + "\nmodel: " + model + "\n");
  };
  const CliResult r = runPilepick("train --threads 1 --config " + config("4"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream log(model + ".log");
  std::string first;
  std::getline(log, first);
  EXPECT_NE(first.find("occluded mask weight 4"), std::string::npos) << first;

  fs::remove(model);
  const CliResult low = runPilepick("train --config " + config("0.5"), dir);
  EXPECT_EQ(low.exit_code, 2);
  EXPECT_NE(low.err.find("t.yaml: mask_occluded_weight: must be in 1..100"), std::string::npos) << low.err;
  EXPECT_FALSE(fs::exists(model));
}

// A seen head, with its pixels, trains alone from a model on the dataset's visible masks and
// the log says so; asking for it alone or for its pixels without the head, or for it alone
// without a model to start from, is bad input.
TEST(TrainCli, TheSeenHeadTrainsAloneOnAModelFromTheDatasetsVisibleMasks) {
  TempDir dir;
  const std::string base = (dir.path() / "base.pt").string(), model = (dir.path() / "seen.pt").string();
  auto config = [&](const std::string& extra, const std::string& out) {
    return dir.write("t.yaml", "name: t\ndataset: " + (smoke() / "coco_train.json").string() +
                                   "\ninput_size: [64, 48]\nwidth: 8\nepochs: 1\nbatch: 2\nseed: 1\n" + extra + "model: " + out + "\n");
  };
  const CliResult first = runPilepick("train --threads 1 --config " + config("", base), dir);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const CliResult r = runPilepick(
      "train --threads 1 --config " + config("seen_head: true\nseen_head_only: true\nseen_pixels: true\ninit: " + base + "\n", model), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream log(model + ".log");
  std::string line;
  std::getline(log, line);
  EXPECT_NE(line.find("seen head only with pixels"), std::string::npos) << line;
  std::getline(log, line);
  EXPECT_NE(line.find("mask 0.0000  seen "), std::string::npos) << line;

  fs::remove(model);
  const CliResult alone = runPilepick("train --config " + config("seen_head_only: true\ninit: " + base + "\n", model), dir);
  EXPECT_EQ(alone.exit_code, 2);
  EXPECT_NE(alone.err.find("t.yaml: seen_head_only: needs seen_head: true"), std::string::npos) << alone.err;
  const CliResult pixels = runPilepick("train --config " + config("seen_pixels: true\n", model), dir);
  EXPECT_EQ(pixels.exit_code, 2);
  EXPECT_NE(pixels.err.find("t.yaml: seen_pixels: needs seen_head: true"), std::string::npos) << pixels.err;
  const CliResult no_init = runPilepick("train --config " + config("seen_head: true\nseen_head_only: true\n", model), dir);
  EXPECT_EQ(no_init.exit_code, 2);
  EXPECT_NE(no_init.err.find("t.yaml: seen_head_only: needs init"), std::string::npos) << no_init.err;
  EXPECT_FALSE(fs::exists(model));
}

// The true full masks give back the true occlusion graph; the learned model is scored
// against the same truth; parallel images change no count.
TEST(EvalOcclusionCli, TrueMasksGiveTheTrueGraphWhateverTheThreads) {
  TempDir dir;
  const std::string gt = (smoke() / "coco_train.json").string();
  auto run = [&](const std::string& threads) {
    const fs::path out = dir.path() / ("t" + threads);
    const CliResult r = runPilepick("eval-occlusion --gt " + gt + " --segmenter oracle --segmenter net --threads " + threads +
                                        " --out " + out.string(), dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("| edge precision"), std::string::npos) << r.out;
    std::ifstream in(out / "occlusion_eval.json");
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  const std::string one = run("1");
  ASSERT_FALSE(one.empty());
  const json report = json::parse(one);
  ASSERT_EQ(report.size(), 2u);
  const json& oracle = report[0];
  const json& net = report[1];
  EXPECT_EQ(oracle["run"], "oracle");
  EXPECT_EQ(oracle["images"], 3);
  EXPECT_GE(oracle["true_edges"].get<int>(), 3);  // piles of six objects overlap
  EXPECT_GE(oracle["edge_precision"].get<double>(), 0.95);
  EXPECT_GE(oracle["edge_recall"].get<double>(), 0.95);
  EXPECT_GE(oracle["overlap_ownership"].get<double>(), 0.95);
  // The truth does not depend on the segmenter; what the model finds is a share of it.
  EXPECT_EQ(net["true_edges"], oracle["true_edges"]);
  EXPECT_LE(net["recalled_edges"].get<int>(), net["true_edges"].get<int>());
  EXPECT_GT(net["recalled_edges"].get<int>(), 0);
  EXPECT_EQ(run("2"), one);
}

TEST(EvalOcclusionCli, BadGroundTruthIsRejectedWithOneLineAndNothingWritten) {
  TempDir dir;
  const fs::path out = dir.path() / "o";
  auto run = [&](const std::string& file) { return runPilepick("eval-occlusion --gt " + file + " --out " + out.string(), dir); };
  CliResult r = run((dir.path() / "none.json").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("none.json"), std::string::npos) << r.err;

  std::ifstream in(smoke() / "coco_train.json");
  json gt = json::parse(in);
  const std::string text = gt.dump();
  r = run(dir.write("cut.json", text.substr(0, text.size() / 2)));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cut.json: byte"), std::string::npos) << r.err;

  // Without depth there is nothing to tell in front from behind.
  gt["images"][1].erase("depth_file_name");
  r = run(dir.write("flat.json", gt.dump()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("flat.json: images[1].depth_file_name: missing: depth is needed"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
}
