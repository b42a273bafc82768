// pilepick train-blocking --pairs TABLE.csv... --segmenter net [--members N | --trees N] [--min-score S] [--held-out TABLE.csv...] --out MODEL.json
#include <iostream>
#include <memory>
#include <optional>

#include "boosting_options.h"
#include "commands.h"
#include "pilepick/pipeline/blocking_model_file.h"
#include "pilepick/pipeline/blocking_training.h"

namespace pilepick::cli {

void addTrainBlocking(CLI::App& app) {
  struct Args {
    std::vector<std::string> tables, held_out;
    std::string segmenter = "net", out;
    BlockingFit fit;
    BoostingFit boosting;
    std::optional<double> useful_exponent;
    double min_score = 0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("train-blocking", "Train the learned blocking judge on pair tables of eval-decisions --pairs");
  cmd->add_option("--pairs", args->tables, "blocking_pairs.csv written by eval-decisions --pairs (several: trained on together)")
      ->required();
  cmd->add_option("--segmenter", args->segmenter, "Learn from the pairs of this segmenter")
      ->check(CLI::IsMember({"oracle", "net"}))
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Model file (JSON)")->required();
  cmd->add_option("--hidden", args->fit.hidden, "Hidden tanh units (0: logistic regression)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  cmd->add_option("--iterations", args->fit.iterations, "Full-batch Adam steps")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--seed", args->fit.seed, "Initial weights (member k: seed + k)")->capture_default_str();
  cmd->add_option("--members", args->fit.members, "Perceptrons trained from other initial weights and averaged")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--threads", args->fit.threads, "Members trained at once (0: one per core); the model does not depend on it")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  addBoostingOptions(*cmd, args->boosting, "pairs");
  cmd->add_option("--useful-exponent", args->useful_exponent,
                  "Stored with the judge: picks decided with it are ranked by P(free) x P(useful) ^ this (unset: 0.5)")
      ->check(CLI::Range(0.01, 4.0));
  cmd->add_option("--min-score", args->min_score,
                  "Learn only from pairs whose two segments both score this or more (the held-out pairs all count)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--held-out", args->held_out, "Pair tables the fit does not see; their log loss is reported");
  cmd->callback([args] {
    useBoosting(args->fit, args->boosting);
    BlockingTrainingReport report;
    BlockingModel model = trainBlocking(args->tables, args->segmenter, args->fit, &report, args->held_out, args->min_score);
    model.setUsefulExponent(args->useful_exponent);
    saveBlockingModel(model, args->out);
    std::cout << "trained on " << report.summary() << "\n";
  });
}

}  // namespace pilepick::cli
