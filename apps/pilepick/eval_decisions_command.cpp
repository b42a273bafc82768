// pilepick eval-decisions --config configs/eval/NAME.yaml [--out DIR]
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "pilepick/core/atomic_file.h"
#include "pilepick/pipeline/decision_eval_job.h"

namespace pilepick::cli {

void addEvalDecisions(CLI::App& app) {
  struct Args {
    std::string config, out, catalog = defaultCatalog();
    int threads = 0;
    bool scenes = false, pairs = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("eval-decisions", "The Decision-maker Accuracy Tool on simulated piles");
  cmd->add_option("--config", args->config, "Evaluation config (configs/eval/*.yaml)")->required();
  cmd->add_option("--out", args->out, "Folder for decisions_eval.json, decisions_eval.md and decisions_piles.jsonl (one line per pile)")->required();
  cmd->add_option("--catalog", args->catalog, "Object catalog (YAML)")->capture_default_str();
  cmd->add_option("--threads", args->threads, "Piles simulated and decided at once (0: one per core)");
  cmd->add_flag("--scenes", args->scenes, "Also write every pile as piles/pile_NNN.yaml, to replay it with pilepick decide");
  cmd->add_flag("--pairs", args->pairs, "Also write blocking_pairs.csv: every candidate blocking pair, its features and the truth, for pilepick train-blocking");
  cmd->callback([args] {
    std::vector<std::string> piles, scenes, pairs;
    const auto runs = evaluateDecisions(args->config, args->catalog, args->threads,
                                        {&piles, args->scenes ? &scenes : nullptr, args->pairs ? &pairs : nullptr});
    if (args->pairs) {
      std::string csv = blockingPairsHeader() + "\n";
      for (const auto& row : pairs) csv += row + "\n";
      writeFileAtomically(std::filesystem::path(args->out) / "blocking_pairs.csv", csv);
    }
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "pile_%03zu.yaml", i);
      writeFileAtomically(std::filesystem::path(args->out) / "piles" / name, scenes[i]);
    }
    std::string lines;
    for (const auto& l : piles) lines += l + "\n";
    writeFileAtomically(std::filesystem::path(args->out) / "decisions_piles.jsonl", lines);
    const std::string md = decisionMarkdown(runs);
    writeFileAtomically(std::filesystem::path(args->out) / "decisions_eval.json", decisionJson(runs));
    writeFileAtomically(std::filesystem::path(args->out) / "decisions_eval.md", md);
    std::cout << md;
  });
}

}  // namespace pilepick::cli
