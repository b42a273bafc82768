// pilepick eval-occlusion --gt COCO.json [--segmenter oracle --segmenter net] --out DIR
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "pilepick/core/atomic_file.h"
#include "pilepick/pipeline/occlusion_eval_job.h"

namespace pilepick::cli {

void addEvalOcclusion(CLI::App& app) {
  struct Args {
    OcclusionEvalJob job;
    std::vector<std::string> segmenters{"oracle"};
    std::string out;
  };
  auto args = std::make_shared<Args>();
  args->job.model = defaultModel();
  CLI::App* cmd = app.add_subcommand("eval-occlusion", "Score predicted occlusion graphs against the renderer's truth");
  cmd->add_option("--gt", args->job.ground_truth, "COCO-amodal JSON of generated piles (with depth)")->required();
  cmd->add_option("--segmenter", args->segmenters, "oracle and/or net; several give a side-by-side table")
      ->capture_default_str()->check(CLI::IsMember({"oracle", "net"}));
  cmd->add_option("--model", args->job.model, "Model file of the net segmenter (FILE,FILE...: an ensemble)")->capture_default_str();
  cmd->add_option("--score", args->job.score_threshold, "Lowest score kept")->capture_default_str();
  cmd->add_option("--mask-threshold", args->job.mask_threshold, "Net only: full-mask probability where a mask ends")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 0.99));
  cmd->add_option("--limit", args->job.limit, "Images scored (0: all)");
  cmd->add_option("--threads", args->job.threads, "Images scored at once (0: one per core)")->capture_default_str()->check(CLI::Range(0, 256));
  cmd->add_option("--out", args->out, "Folder for occlusion_eval.json and occlusion_eval.md")->required();
  cmd->callback([args] {
    std::vector<std::pair<std::string, OcclusionTally>> runs;
    for (const std::string& s : args->segmenters) {
      OcclusionEvalJob job = args->job;
      job.segmenter = s;
      runs.emplace_back(s, evaluateOcclusion(job));
    }
    const std::string md = occlusionMarkdown(runs);
    writeFileAtomically(std::filesystem::path(args->out) / "occlusion_eval.json", occlusionJson(runs));
    writeFileAtomically(std::filesystem::path(args->out) / "occlusion_eval.md", md);
    std::cout << md;
  });
}

}  // namespace pilepick::cli
