#include "pilepick/decision/likely_picks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "pick_features.h"
#include "pilepick/decision/blocking_model.h"
#include "pilepick/decision/shape_fit.h"

namespace pilepick {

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
  for (LikelyPick& c : out) {
    const auto from_toward = p_of.find({c.toward, c.segment});
    const pick_features::PickView view{c,
                                       segments[c.segment],
                                       segments[c.toward],
                                       params.shape_fits && c.segment < static_cast<int>(params.shape_fits->fits.size())
                                           ? &params.shape_fits->fits[c.segment]
                                           : nullptr,
                                       is_target[c.segment] != 0,
                                       max_into[c.segment],
                                       max_out[c.segment],
                                       pairs_into[c.segment],
                                       steps[c.segment],
                                       picks[c.toward].free,
                                       out.front().rank,
                                       static_cast<int>(targets.size()),
                                       static_cast<int>(out.size()),
                                       highest,
                                       from_toward != p_of.end() ? from_toward->second : 0.0,
                                       log_free_weighted[c.segment]};
    c.features = pick_features::featuresOf(view);
  }
  if (const BlockingModel* ranker = params.model->pickRanker()) {
    for (LikelyPick& c : out) c.score = c.rank = ranker->probability(c.features);
    std::stable_sort(out.begin(), out.end(), byRank);
  }
  return out;
}

}  // namespace pilepick
