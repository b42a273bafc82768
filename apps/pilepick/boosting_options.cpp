#include "boosting_options.h"

namespace pilepick::cli {

void addBoostingOptions(CLI::App& cmd, BoostingFit& boosting, const std::string& rows) {
  boosting.trees = 0;
  cmd.add_option("--trees", boosting.trees, "Boosted trees instead of perceptrons (0: perceptrons)")
      ->check(CLI::Range(0, 20000))
      ->capture_default_str();
  cmd.add_option("--depth", boosting.depth, "Trees: splits from the root to a leaf")->check(CLI::Range(1, 16))->capture_default_str();
  cmd.add_option("--rate", boosting.learning_rate, "Trees: what each tree's leaves are shrunk by")
      ->check(CLI::Range(1e-4, 1.0))
      ->capture_default_str();
  cmd.add_option("--min-leaf", boosting.min_leaf_weight, "Trees: least sum of p (1 - p) in a leaf")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  cmd.add_option("--row-share", boosting.row_share, "Trees: share of the " + rows + " each tree sees, drawn with --seed")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
}

void useBoosting(BlockingFit& fit, BoostingFit boosting) {
  if (boosting.trees <= 0) return;
  boosting.seed = fit.seed;
  fit.boosting = boosting;
}

}  // namespace pilepick::cli
