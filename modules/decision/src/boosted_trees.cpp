#include "pilepick/decision/boosted_trees.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string>

#include "pilepick/core/parallel.h"

namespace pilepick {
namespace {

double sigmoid(double z) { return z >= 0 ? 1.0 / (1.0 + std::exp(-z)) : std::exp(z) / (1.0 + std::exp(z)); }

double withDigits(double v, int digits) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return std::strtod(text, nullptr);
}

// A number with few decimal digits strictly between a < b: it splits the values as the
// midpoint does, and a model file writes it in a few characters.
double shortBetween(double a, double b) {
  for (int digits = 1; digits < 17; ++digits) {
    const double r = withDigits(0.5 * (a + b), digits);
    if (r > a && r < b) return r;
  }
  return 0.5 * (a + b);
}

// Where an input may be cut: between neighbouring distinct values, all of them when there
// are few, else those at its quantiles. A value v falls in bin b when cuts[b - 1] < v <= cuts[b].
std::vector<double> cutsOf(const Eigen::Ref<const Eigen::VectorXd>& column, int bins) {
  std::vector<double> v(column.data(), column.data() + column.size());
  std::sort(v.begin(), v.end());
  std::vector<double> distinct = v;
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::vector<double> cuts;
  if (static_cast<int>(distinct.size()) <= bins) {
    for (std::size_t k = 0; k + 1 < distinct.size(); ++k) cuts.push_back(shortBetween(distinct[k], distinct[k + 1]));
    return cuts;
  }
  for (int k = 1; k < bins; ++k) {
    const double q = v[static_cast<std::size_t>(static_cast<double>(k) * static_cast<double>(v.size()) / bins)];
    if (q >= distinct.back()) break;
    const double cut = shortBetween(q, *std::upper_bound(distinct.begin(), distinct.end(), q));
    if (cuts.empty() || cut > cuts.back()) cuts.push_back(cut);
  }
  return cuts;
}

struct Split {
  int feature = -1, bin = -1;
  double gain = 0;
};

struct Grower {
  const BoostingFit& fit;
  std::vector<std::vector<double>> cuts;        // [feature]
  std::vector<std::vector<std::uint8_t>> bins;  // [feature][row]
  std::vector<double> g, h;
  std::vector<int> split_bin;  // [node] of the tree being grown: the bin its split keeps on the left

  // Six digits are far finer than any leaf needs, and the rows move by what the file holds.
  double leafValue(double gs, double hs) const { return withDigits(-fit.learning_rate * gs / (hs + fit.l2), 6); }
  double score(double gs, double hs) const { return gs * gs / (hs + fit.l2); }

  Split bestSplit(const std::vector<int>& rows, double gs, double hs) const {
    const int d = static_cast<int>(cuts.size());
    std::vector<Split> best(static_cast<std::size_t>(d));
    forEachIndex(static_cast<std::size_t>(d), fit.threads, [&](std::size_t f) {
      const std::size_t m = cuts[f].size() + 1;
      if (m < 2) return;
      std::vector<double> G(m, 0.0), H(m, 0.0);
      for (int r : rows) {
        const std::uint8_t b = bins[f][static_cast<std::size_t>(r)];
        G[b] += g[static_cast<std::size_t>(r)];
        H[b] += h[static_cast<std::size_t>(r)];
      }
      double gl = 0, hl = 0;
      const double parent = score(gs, hs);
      for (std::size_t b = 0; b + 1 < m; ++b) {
        gl += G[b];
        hl += H[b];
        const double hr = hs - hl;
        if (hl < fit.min_leaf_weight || hr < fit.min_leaf_weight) continue;
        const double gain = score(gl, hl) + score(gs - gl, hr) - parent;
        if (gain > best[f].gain) best[f] = {static_cast<int>(f), static_cast<int>(b), gain};
      }
    });
    Split out;
    for (const Split& s : best)
      if (s.feature >= 0 && s.gain > out.gain + 1e-12) out = s;
    return out;
  }

  // Grows node `at` of `tree` over `rows` down to `depth_left` more splits.
  void grow(RegressionTree& tree, int at, const std::vector<int>& rows, int depth_left) {
    double gs = 0, hs = 0;
    for (int r : rows) {
      gs += g[static_cast<std::size_t>(r)];
      hs += h[static_cast<std::size_t>(r)];
    }
    tree[at].value = leafValue(gs, hs);
    if (depth_left == 0) return;
    const Split s = bestSplit(rows, gs, hs);
    if (s.feature < 0) return;
    std::vector<int> left, right;
    for (int r : rows) (bins[s.feature][static_cast<std::size_t>(r)] <= s.bin ? left : right).push_back(r);
    const int l = static_cast<int>(tree.size());
    tree.resize(tree.size() + 2);
    split_bin.resize(tree.size(), -1);
    tree[at] = {s.feature, cuts[s.feature][s.bin], l, l + 1, 0.0};
    split_bin[at] = s.bin;
    grow(tree, l, left, depth_left - 1);
    grow(tree, l + 1, right, depth_left - 1);
  }
};

}  // namespace

double BoostedTrees::logit(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  double z = base;
  for (const RegressionTree& t : trees) {
    int at = 0;
    while (t[at].feature >= 0) at = x[t[at].feature] <= t[at].threshold ? t[at].left : t[at].right;
    z += t[at].value;
  }
  return z;
}

void BoostedTrees::check(int inputs) const {
  if (!std::isfinite(base)) throw std::invalid_argument("boosted trees: the base is not finite");
  for (std::size_t k = 0; k < trees.size(); ++k) {
    const RegressionTree& t = trees[k];
    const std::string where = "boosted trees: tree " + std::to_string(k);
    if (t.empty()) throw std::invalid_argument(where + " has no node");
    for (std::size_t i = 0; i < t.size(); ++i) {
      const TreeNode& n = t[i];
      const int size = static_cast<int>(t.size()), self = static_cast<int>(i);
      if (n.feature >= inputs) throw std::invalid_argument(where + " reads input " + std::to_string(n.feature) + " of " + std::to_string(inputs));
      if (n.feature >= 0 && (n.left <= self || n.right <= self || n.left >= size || n.right >= size || !std::isfinite(n.threshold)))
        throw std::invalid_argument(where + ", node " + std::to_string(i) + ": a child out of order or a threshold not finite");
      if (n.feature < 0 && !std::isfinite(n.value)) throw std::invalid_argument(where + ", node " + std::to_string(i) + ": a value not finite");
    }
  }
}

BoostedTrees fitBoostedTrees(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const BoostingFit& fit) {
  const Eigen::Index n = x.rows(), d = x.cols();
  if (n == 0 || d == 0) throw std::invalid_argument("boosted trees: no training rows");
  if (y.size() != n) throw std::invalid_argument("boosted trees: " + std::to_string(y.size()) + " labels for " + std::to_string(n) + " rows");
  if (!x.allFinite()) throw std::invalid_argument("boosted trees: an input is not finite");
  if (fit.trees < 0 || fit.depth < 1 || fit.depth > 16 || !(fit.learning_rate > 0) || !(fit.l2 >= 0) ||
      !(fit.min_leaf_weight >= 0) || fit.bins < 2 || fit.bins > 256 || !(fit.row_share > 0 && fit.row_share <= 1))
    throw std::invalid_argument("boosted trees: a fit parameter is out of range");
  const double positives = y.sum();
  if (positives <= 0 || positives >= n) throw std::invalid_argument("boosted trees: the rows hold one label only");

  Grower grower{fit, {}, {}, {}, {}, {}};
  for (Eigen::Index f = 0; f < d; ++f) {
    grower.cuts.push_back(cutsOf(x.col(f), fit.bins));
    const std::vector<double>& c = grower.cuts.back();
    std::vector<std::uint8_t> b(static_cast<std::size_t>(n));
    for (Eigen::Index r = 0; r < n; ++r)
      b[static_cast<std::size_t>(r)] = static_cast<std::uint8_t>(std::lower_bound(c.begin(), c.end(), x(r, f)) - c.begin());
    grower.bins.push_back(std::move(b));
  }

  BoostedTrees model;
  model.base = std::log(positives / (static_cast<double>(n) - positives));
  std::vector<double> logit(static_cast<std::size_t>(n), model.base);
  grower.g.assign(static_cast<std::size_t>(n), 0.0);
  grower.h.assign(static_cast<std::size_t>(n), 0.0);
  std::mt19937 rng(fit.seed);
  const auto keep_below = static_cast<std::uint64_t>(fit.row_share * 4294967296.0);
  std::vector<int> rows;
  for (int t = 0; t < fit.trees; ++t) {
    rows.clear();
    for (Eigen::Index r = 0; r < n; ++r) {
      const auto i = static_cast<std::size_t>(r);
      const double p = sigmoid(logit[i]);
      grower.g[i] = p - y[r];
      grower.h[i] = p * (1 - p);
      if (fit.row_share >= 1 || rng() < keep_below) rows.push_back(static_cast<int>(r));
    }
    if (rows.empty()) continue;
    RegressionTree tree(1);
    grower.split_bin.assign(1, -1);
    grower.grow(tree, 0, rows, fit.depth);
    // Every row moves, the ones this tree did not see too; the bins route them as the thresholds do.
    for (std::size_t r = 0; r < logit.size(); ++r) {
      int at = 0;
      while (tree[at].feature >= 0)
        at = grower.bins[tree[at].feature][r] <= grower.split_bin[at] ? tree[at].left : tree[at].right;
      logit[r] += tree[at].value;
    }
    model.trees.push_back(std::move(tree));
  }
  return model;
}

}  // namespace pilepick
