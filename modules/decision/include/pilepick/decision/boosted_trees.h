#pragma once
/// \file
/// \brief Gradient-boosted regression trees for a binary label: a sum of small trees on the
/// log-odds, each fitted by one Newton step of the log loss on histograms of the inputs.
/// Counts, millimetres and shares mix in one pair's evidence; trees split each on its own
/// scale and find thresholds ("under 2 mm", "more than 6 cells") a smooth unit has to bend to.
#include <vector>

#include <Eigen/Core>

namespace pilepick {

/// \brief One node of a tree: a split (`feature` >= 0; x[feature] <= threshold goes to
/// `left`) or a leaf (`feature` < 0) that adds `value` to the log-odds.
struct TreeNode {
  int feature = -1;
  double threshold = 0;
  int left = -1, right = -1;
  double value = 0;
};

/// \brief Nodes of one tree, the root first; a child's index is always past its parent's.
using RegressionTree = std::vector<TreeNode>;

struct BoostedTrees {
  double base = 0;  ///< log-odds before any tree
  std::vector<RegressionTree> trees;

  /// \brief base plus every tree's leaf for `x` (at least as many values as the trees read).
  double logit(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  /// \brief Throws std::invalid_argument when a node names a feature outside [0, inputs), a
  /// child before its parent or past the tree's end, or a value or threshold that is not finite.
  void check(int inputs) const;
};

/// \brief How fitBoostedTrees grows its trees.
struct BoostingFit {
  int trees = 400;
  int depth = 4;                ///< splits from the root to a leaf, at most
  double learning_rate = 0.05;  ///< shrinks each tree's leaves
  double l2 = 1;                ///< on the leaf values, in units of the log loss's curvature
  double min_leaf_weight = 2;   ///< least sum of p (1 - p) a leaf may hold
  int bins = 64;                ///< threshold candidates per input, at its quantiles
  double row_share = 1;         ///< rows each tree sees, drawn with `seed` (1: all)
  unsigned seed = 1;
  int threads = 0;              ///< inputs scanned at once (0: one per core); the trees do not depend on it
};

/// \brief Fits trees to rows `x` and labels `y` (0 or 1). Deterministic for a seed, whatever
/// the threads. Throws std::invalid_argument on empty or mis-sized input, a non-finite value,
/// a parameter out of range, or one label only.
BoostedTrees fitBoostedTrees(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const BoostingFit& fit = {});

}  // namespace pilepick
