// pilepick eval-decisions --config configs/eval/NAME.yaml --out DIR [--first-pile N] [--piles N] [--scenes]
//   [--piles-from DIR] [--pairs] [--model FILE] [--blocking-model SEGMENTER=FILE|none]... [--resume]
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "pilepick/config/decision_eval_config.h"
#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"
#include "pilepick/pipeline/decision_eval_job.h"
#include "pilepick/segment/net_segmenter.h"

namespace pilepick::cli {
namespace {

// A whole number in lo..hi given to `option`. Read here rather than by CLI11, whose
// message would take a second line.
int wholeNumber(const std::string& option, const std::string& text, int lo, int hi) {
  const std::string problem =
      "must be a whole number in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got '" + text + "'";
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(option, "", problem);
  const int v = std::stoi(text);
  if (v < lo || v > hi) throw InputError(option, "", problem);
  return v;
}

}  // namespace

void addEvalDecisions(CLI::App& app) {
  struct Args {
    std::string config, out, catalog = defaultCatalog(), piles_from, model, first_pile, piles;
    std::vector<std::string> judges;
    int threads = 0;
    bool scenes = false, pairs = false, resume = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("eval-decisions", "The Decision-maker Accuracy Tool on simulated piles");
  cmd->add_option("--config", args->config, "Evaluation config (configs/eval/*.yaml)")->required();
  cmd->add_option("--out", args->out, "Folder for decisions_eval.json, decisions_eval.md and decisions_piles.jsonl (one line per pile)")->required();
  cmd->add_option("--catalog", args->catalog, "Object catalog (YAML)")->capture_default_str();
  CLI::Option* first_pile = cmd->add_option("--first-pile", args->first_pile,
                                             "Index of the first pile, instead of the config's first_pile: a long run goes in parts")
                                ->type_name("INT");
  CLI::Option* piles = cmd->add_option("--piles", args->piles, "How many piles, instead of the config's")->type_name("INT");
  cmd->add_option("--threads", args->threads, "Piles simulated and decided at once (0: one per core)");
  cmd->add_flag("--scenes", args->scenes, "Also write every pile as piles/pile_NNN.yaml, to replay it with pilepick decide");
  cmd->add_option("--piles-from", args->piles_from,
                  "Read the piles from DIR/piles/, where a run of the same config saved them with --scenes, instead of dropping them again")
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("--pairs", args->pairs, "Also write blocking_pairs.csv: every candidate blocking pair, its features and the truth, for pilepick train-blocking");
  cmd->add_option("--model", args->model, "The net's model file instead of the config's (FILE,FILE...: an ensemble)");
  cmd->add_flag("--resume", args->resume, "Go on with the piles a killed run left in --out");
  cmd->add_option("--blocking-model", args->judges,
                  "SEGMENTER=FILE: that segmenter's learned blocking judge instead of the config's (FILE \"none\": the thresholds); repeatable");
  cmd->callback([args, first_pile, piles] {
    DecisionEvalOverrides overrides;
    if (first_pile->count()) overrides.first_pile = wholeNumber("--first-pile", args->first_pile, 0, kMaxDecisionEvalPiles);
    if (piles->count()) overrides.piles = wholeNumber("--piles", args->piles, 1, kMaxDecisionEvalPiles);
    // Paths on the command line are the caller's, not the data folder's.
    for (const std::string& file : args->model.empty() ? std::vector<std::string>{} : modelFiles(args->model)) {
      if (!std::filesystem::is_regular_file(file)) throw InputError("--model", "", "file '" + file + "' does not exist");
      overrides.model += (overrides.model.empty() ? "" : ",") + std::filesystem::absolute(file).string();
    }
    for (const std::string& j : args->judges) {
      const auto eq = j.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == j.size())
        throw InputError("--blocking-model", "", "'" + j + "' is not SEGMENTER=FILE");
      const std::string segmenter = j.substr(0, eq), file = j.substr(eq + 1);
      if (overrides.blocking_models.count(segmenter)) throw InputError("--blocking-model", segmenter, "given twice");
      if (file != "none" && !std::filesystem::is_regular_file(file))
        throw InputError("--blocking-model", segmenter, "file '" + file + "' does not exist");
      overrides.blocking_models[segmenter] = file == "none" ? file : std::filesystem::absolute(file).string();
    }
    std::vector<std::string> piles, pairs;
    std::vector<std::pair<std::string, std::string>> scenes;
    const std::string piles_dir = args->piles_from.empty() ? "" : (std::filesystem::path(args->piles_from) / "piles").string();
    // Each finished pile is kept in --out/partial/ until the run's files are written.
    const std::filesystem::path out = args->out, partial = out / "partial";
    if (std::filesystem::exists(partial) && !args->resume)
      throw InputError(partial.string(), "", "holds the piles of a run that was stopped: --resume to go on with it");
    const bool fresh_out = !std::filesystem::exists(out);
    std::vector<std::pair<std::string, DecisionTally>> runs;
    try {
      runs = evaluateDecisions(args->config, args->catalog, args->threads,
                               {&piles, args->scenes ? &scenes : nullptr, args->pairs ? &pairs : nullptr, partial.string()},
                               piles_dir, overrides);
    } catch (const InputError&) {
      // Bad input found half-way leaves nothing behind; a resumed run keeps what it had.
      if (!args->resume) std::filesystem::remove_all(fresh_out ? out : partial);
      throw;
    }
    if (args->pairs) {
      std::string csv = blockingPairsHeader() + "\n";
      for (const auto& row : pairs) csv += row + "\n";
      writeFileAtomically(out / "blocking_pairs.csv", csv);
    }
    for (const auto& [name, text] : scenes) writeFileAtomically(out / "piles" / name, text);
    std::string lines;
    for (const auto& l : piles) lines += l + "\n";
    writeFileAtomically(out / "decisions_piles.jsonl", lines);
    const std::string md = decisionMarkdown(runs);
    writeFileAtomically(out / "decisions_eval.json", decisionJson(runs));
    writeFileAtomically(out / "decisions_eval.md", md);
    std::filesystem::remove_all(partial);
    std::cout << md << planningTimes(runs);
  });
}

}  // namespace pilepick::cli
