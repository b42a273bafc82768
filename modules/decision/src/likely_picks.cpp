#include "pilepick/decision/likely_picks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "pilepick/decision/blocking_model.h"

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
  for (const auto& q : pairs) picks[q.blocked].free *= 1 - q.p;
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
  std::stable_sort(out.begin(), out.end(), [&](const LikelyPick& a, const LikelyPick& b) {
    if (a.rank != b.rank) return a.rank > b.rank;
    return is_target[a.segment] && !is_target[b.segment];
  });
  return out;
}

}  // namespace pilepick
