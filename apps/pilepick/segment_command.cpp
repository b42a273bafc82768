// pilepick segment --model M INPUT --out DIR | pilepick eval --pred P.json --gt COCO.json|DIR
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"
#include "pilepick/pipeline/segment_job.h"
#include "pilepick/scene/catalog.h"

namespace pilepick::cli {

void addSegment(CLI::App& app) {
  auto job = std::make_shared<SegmentJob>();
  job->catalog = defaultCatalog();
  job->model = defaultModel();
  CLI::App* cmd = app.add_subcommand("segment", "Predict full (amodal) masks with the learned segmenter");
  cmd->add_option("input", job->input, "RGB PNG, scene YAML, COCO-amodal JSON, dataset folder or BOP split folder")->required();
  cmd->add_option("--model", job->model, "Model file (FILE,FILE...: an ensemble)")->capture_default_str();
  cmd->add_option("--out", job->out, "Output folder: predictions.json (COCO results) and overlays/")->required();
  cmd->add_option("--score", job->score_threshold, "Lowest score kept")->capture_default_str();
  cmd->add_option("--views", job->views, "Mirror views averaged: 1, 2 or 4")->check(CLI::IsMember({1, 2, 4}))->capture_default_str();
  cmd->add_option("--catalog", job->catalog, "Object catalog (YAML)")->capture_default_str();
  cmd->callback([job] {
    const int n = runSegmentJob(*job);
    std::cout << "segmented " << n << " images -> " << (std::filesystem::path(job->out) / "predictions.json").string() << "\n";
  });
}

void addEval(CLI::App& app) {
  struct Args {
    std::string pred, gt, out, annotation = "full", catalog = defaultCatalog();
    double score = SegmentJob{}.score_threshold;  // what `segment` keeps by default
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("eval", "Score predictions (COCO results) against a COCO-amodal file or a BOP split folder");
  cmd->add_option("--pred", args->pred, "Predictions (COCO results JSON)")->required();
  cmd->add_option("--gt", args->gt, "Ground truth: COCO-amodal JSON, a dataset folder holding one, or a BOP split folder (scene_gt.json and masks)")->required();
  cmd->add_option("--annotation", args->annotation, "Compare with full or visible masks")
      ->capture_default_str()->check(CLI::IsMember({"full", "visible"}));
  cmd->add_option("--score", args->score, "Lowest score of a detected object")->capture_default_str();
  cmd->add_option("--out", args->out, "Folder for eval.json and eval.md (default: beside the predictions)");
  cmd->add_option("--catalog", args->catalog, "Object catalog, for class names")->capture_default_str();
  cmd->callback([args] {
    const SegmentationReport r = evaluateFiles(args->pred, args->gt, args->annotation, args->score);
    std::map<int, std::string> names;
    const Catalog catalog = Catalog::load(args->catalog);
    for (const auto& c : catalog.classes()) names[c.id] = c.name;
    const std::filesystem::path out = args->out.empty() ? std::filesystem::path(args->pred).parent_path() : std::filesystem::path(args->out);
    const std::string md = reportMarkdown(r, names, std::filesystem::path(args->pred).filename().string() + " vs " +
                                                        std::filesystem::path(args->gt).filename().string() + " (" + args->annotation + " masks)");
    writeFileAtomically(out / "eval.json", reportJson(r, names));
    writeFileAtomically(out / "eval.md", md);
    std::cout << md;
  });
}

}  // namespace pilepick::cli
