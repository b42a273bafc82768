#include "pilepick/decision/likely_picks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "pilepick/core/mask.h"
#include "pilepick/decision/blocking_model.h"
#include "pilepick/decision/shape_fit.h"

namespace pilepick {

const std::vector<std::string>& pickFeatureNames() {
  static const std::vector<std::string> names = {
      "log_free",          "log_useful",        "is_target",          "score",          "toward_score",
      "hidden_fraction",   "toward_hidden",     "max_p_into",         "pairs_into",     "chain_steps",
      "toward_log_free",   "log_rank_share",    "targets",            "top_below_highest", "log_full_px",
      "log_visible_px",    "shape_fitted",      "fit_residual_mm",    "fit_outside_mask", "max_p_out",
      "p_from_toward",     "candidates",        "top_height",         "log_free_weighted"};
  return names;
}

std::vector<LikelyPick> likelyPicks(const std::vector<int>& targets, const Segments& segments, const OcclusionGraph& graph,
                                    const BlockingParams& params) {
  if (!params.model) throw std::invalid_argument("likelyPicks needs a learned blocking judge");
  if (targets.empty()) throw std::invalid_argument("likelyPicks needs a target segment");
  const int n = static_cast<int>(segments.size());
  for (int target : targets)
    if (target < 0 || target >= n) throw std::invalid_argument("target segment " + std::to_string(target) + " does not exist");
  struct Pair {
    int blocker, blocked;
    double p;
  };
  std::vector<Pair> pairs;
  for (const BlockingPair& c : blockingCandidates(segments, graph, params))
    pairs.push_back({c.blocker, c.blocked, params.model->probability(c.features)});

  std::vector<LikelyPick> picks(n);
  for (int i = 0; i < n; ++i) picks[i].segment = i;
  std::vector<double> max_into(n, 0), max_out(n, 0), log_free_weighted(n, 0);
  std::map<std::pair<int, int>, double> p_of;
  std::vector<int> pairs_into(n, 0), steps(n, 0);
  for (const auto& q : pairs) {
    picks[q.blocked].free *= 1 - q.p;
    max_into[q.blocked] = std::max(max_into[q.blocked], q.p);
    max_out[q.blocker] = std::max(max_out[q.blocker], q.p);
    // A doubtful blocker is often no object at all: it weighs as much as it is sure.
    log_free_weighted[q.blocked] += std::log(std::max(1 - static_cast<double>(segments[q.blocker].score) * q.p, 1e-6));
    p_of[{q.blocker, q.blocked}] = q.p;
    if (q.p >= 0.1) ++pairs_into[q.blocked];
  }
  // The most probable chain into a target: at most n - 1 rounds of relaxation, since
  // every factor is at most 1 and no chain gains by a cycle.
  std::vector<char> is_target(n, 0);
  for (int target : targets) {
    is_target[target] = 1;
    picks[target].useful = 1;
    picks[target].toward = target;
  }
  for (int round = 0; round + 1 < n; ++round) {
    bool changed = false;
    for (const auto& q : pairs) {
      const double via = q.p * picks[q.blocked].useful;
      if (via > picks[q.blocker].useful) {
        picks[q.blocker].useful = via;
        picks[q.blocker].toward = picks[q.blocked].toward;
        steps[q.blocker] = steps[q.blocked] + 1;
        changed = true;
      }
    }
    if (!changed) break;
  }
  std::vector<LikelyPick> out;
  for (auto& c : picks)
    if (c.useful > 0) {
      c.score = c.free * c.useful;
      c.rank = c.free * std::pow(c.useful, params.useful_exponent);
      out.push_back(c);
    }
  auto byRank = [&](const LikelyPick& a, const LikelyPick& b) {
    if (a.rank != b.rank) return a.rank > b.rank;
    return is_target[a.segment] && !is_target[b.segment];
  };
  std::stable_sort(out.begin(), out.end(), byRank);
  double highest = -1e9;
  for (const Segment& s : segments) highest = std::max(highest, s.top.z());
  auto safeLog = [](double v) { return std::log(std::max(v, 1e-6)); };
  for (LikelyPick& c : out) {
    const Segment& s = segments[c.segment];
    const Segment& t = segments[c.toward];
    const ShapeFit* fit = params.shape_fits && c.segment < static_cast<int>(params.shape_fits->fits.size())
                              ? &params.shape_fits->fits[c.segment]
                              : nullptr;
    c.features = {safeLog(c.free),
                  safeLog(c.useful),
                  is_target[c.segment] ? 1.0 : 0.0,
                  s.score,
                  t.score,
                  s.hidden_fraction,
                  t.hidden_fraction,
                  max_into[c.segment],
                  static_cast<double>(pairs_into[c.segment]),
                  static_cast<double>(steps[c.segment]),
                  safeLog(picks[c.toward].free),
                  safeLog(c.rank / std::max(out.front().rank, 1e-12)),
                  static_cast<double>(targets.size()),
                  highest - s.top.z(),
                  std::log1p(static_cast<double>(countPixels(s.full))),
                  std::log1p(static_cast<double>(countPixels(s.visible))),
                  fit && fit->fitted ? 1.0 : 0.0,
                  fit && fit->fitted ? 1000 * fit->residual : 0.0,
                  fit && fit->fitted ? fit->outside_mask : 0.0,
                  max_out[c.segment],
                  p_of.count({c.toward, c.segment}) ? p_of.at({c.toward, c.segment}) : 0.0,
                  static_cast<double>(out.size()),
                  s.top.z(),
                  log_free_weighted[c.segment]};
  }
  if (const BlockingModel* ranker = params.model->pickRanker()) {
    for (LikelyPick& c : out) c.score = c.rank = ranker->probability(c.features);
    std::stable_sort(out.begin(), out.end(), byRank);
  }
  return out;
}

}  // namespace pilepick
