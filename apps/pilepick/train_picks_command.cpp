// pilepick train-picks --records decisions_piles.jsonl... --judge JUDGE.json --out JUDGE.json [--trees N] [--held-out RECORDS...]
#include <iostream>
#include <memory>

#include "boosting_options.h"
#include "commands.h"
#include "pilepick/pipeline/blocking_model_file.h"
#include "pilepick/pipeline/pick_ranker_training.h"

namespace pilepick::cli {

void addTrainPicks(CLI::App& app) {
  struct Args {
    std::vector<std::string> records, held_out;
    std::string judge, segmenter = "net", out;
    BlockingFit fit;
    BoostingFit boosting;
  };
  auto args = std::make_shared<Args>();
  args->fit.hidden = 0;
  CLI::App* cmd = app.add_subcommand(
      "train-picks", "Fit a judge's pick ranker on the candidate picks of eval-decisions records decided with other judges");
  cmd->add_option("--records", args->records,
                  "decisions_piles.jsonl of eval-decisions runs whose piles the judge that decided them had not learned from")
      ->required();
  cmd->add_option("--judge", args->judge, "The blocking judge the ranker ranks the picks of")->required();
  cmd->add_option("--segmenter", args->segmenter, "Learn from the picks of this segmenter")
      ->check(CLI::IsMember({"oracle", "net"}))
      ->capture_default_str();
  cmd->add_option("--out", args->out, "The judge with its pick ranker (JSON)")->required();
  cmd->add_option("--hidden", args->fit.hidden, "Hidden tanh units (0: logistic regression)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  cmd->add_option("--iterations", args->fit.iterations, "Full-batch Adam steps")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--seed", args->fit.seed, "Initial weights, or the rows each tree sees")->capture_default_str();
  addBoostingOptions(*cmd, args->boosting, "picks");
  cmd->add_option("--held-out", args->held_out, "Records the fit does not see; how the ranker picks on them is reported");
  cmd->callback([args] {
    useBoosting(args->fit, args->boosting);
    BlockingModel judge = loadBlockingModel(args->judge);
    PickTrainingReport report;
    judge.setPickRanker(trainPickRanker(args->records, args->segmenter, args->fit, &report, args->held_out));
    saveBlockingModel(judge, args->out);
    std::cout << "pick ranker on " << report.summary() << "\n";
  });
}

}  // namespace pilepick::cli
