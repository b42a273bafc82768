#include "pilepick/decision/picking_order.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace pilepick {

std::vector<int> rankByPreference(const std::vector<int>& candidates, const BlockingRelation& relation,
                                  const Segments& segments, double height_tie) {
  std::vector<int> left = candidates, out;
  while (!left.empty()) {
    double highest = -std::numeric_limits<double>::infinity();
    for (int i : left) highest = std::max(highest, topHeight(segments[i]));
    // Nearest the target first: a direct blocker is certainly in the way, one "through
    // others" only if every link of its chain is right. Then among the (equally) highest:
    // most target hidden, then higher, then lower index.
    auto better = [&](int a, int b) {
      const int sa = relation.stepsToTarget(a), sb = relation.stepsToTarget(b);
      if (sa != sb) return sa < sb;
      const bool ta = topHeight(segments[a]) >= highest - height_tie, tb = topHeight(segments[b]) >= highest - height_tie;
      if (ta != tb) return ta;
      const int pa = relation.occludedTargetPx(a), pb = relation.occludedTargetPx(b);
      if (pa != pb) return pa > pb;
      const double ha = topHeight(segments[a]), hb = topHeight(segments[b]);
      if (ha != hb) return ha > hb;
      return a < b;
    };
    const auto best = std::min_element(left.begin(), left.end(), better);
    out.push_back(*best);
    left.erase(best);
  }
  return out;
}

std::vector<int> pickingOrder(const BlockingRelation& relation, const Segments& segments, double height_tie) {
  std::vector<int> left = relation.blockers(), order;
  left.push_back(relation.target());
  while (!left.empty()) {
    std::vector<int> ready;
    for (int i : left) {
      const auto bs = relation.blockersOf(i);
      const bool free = std::none_of(bs.begin(), bs.end(), [&](int b) {
        return std::find(left.begin(), left.end(), b) != left.end();
      });
      if (free) ready.push_back(i);
    }
    // BlockingRelation breaks every cycle, so something is always ready.
    if (ready.empty()) throw std::logic_error("pickingOrder: the blocking relation still has a cycle");
    // The target goes last even if a stray segment were ready beside it.
    if (ready.size() > 1) ready.erase(std::remove(ready.begin(), ready.end(), relation.target()), ready.end());
    const int next = rankByPreference(ready, relation, segments, height_tie).front();
    order.push_back(next);
    left.erase(std::find(left.begin(), left.end(), next));
  }
  return order;
}

}  // namespace pilepick
