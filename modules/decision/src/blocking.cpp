#include "pilepick/decision/blocking.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <stdexcept>
#include <string>
#include <tuple>

#include "pair_check.h"
#include "pair_features.h"
#include "pilepick/decision/blocking_model.h"
#include "text.h"

namespace pilepick {

using namespace pair_check;

namespace {

// Cycle-breaking order: ambiguous occlusion is the weakest evidence, then corridor, then
// occlusion; within a kind, the strength.
int category(const BlockingEdge& e) {
  if (e.reason == BlockReason::Corridor) return 1;
  return e.ambiguous ? 0 : 2;
}

BlockingEdge occlusionEdge(const OcclusionEdge& g, const Segments& segments) {
  BlockingEdge e;
  e.blocker = g.occluder;
  e.blocked = g.occludee;
  e.reason = BlockReason::Occlusion;
  e.overlap_px = g.overlap_px;
  e.blocker_front_px = g.occluder_front_px;
  e.depth_gap = g.depth_gap;
  e.ambiguous = g.ambiguous;
  // How decisively the blocker's surface wins where the two full masks overlap.
  e.strength = g.overlap_px > 0 ? std::clamp(double(g.occluder_front_px) / g.overlap_px, 0.0, 1.0) : 0.0;
  e.height_above = topHeight(segments[g.occluder]) - topHeight(segments[g.occludee]);
  e.evidence = text::segment(segments, e.blocker) + " covers " + text::segment(segments, e.blocked) + " (occlusion: " +
               std::to_string(g.overlap_px) + " px overlap, " + std::to_string(g.occluder_front_px) +
               " px in front, depth gap " + text::num("%.3f", g.depth_gap) + " m" + (g.ambiguous ? ", ambiguous" : "") +
               ")";
  return e;
}

BlockingEdge corridorEdge(int j, int i, const PairCheck& c, bool by_box, const Segments& segments) {
  const Segment& b = segments[j];
  BlockingEdge e;
  e.blocker = j;
  e.blocked = i;
  e.reason = BlockReason::Corridor;
  e.corridor_points = c.corridor_points;
  e.corridor_overlap = c.box_overlap;
  e.height_above = c.height_above;
  const double point_share = b.points.empty() ? 0.0 : double(c.corridor_points) / b.points.size();
  e.strength = std::clamp(std::max(point_share, by_box ? c.box_overlap : 0.0), 0.0, 1.0);
  e.evidence = text::segment(segments, j) + " intrudes into the lift corridor of " + text::segment(segments, i) + " (corridor: " +
               std::to_string(c.corridor_points) + " visible points above its top, full-box footprint overlap " +
               text::num("%.0f", 100 * c.box_overlap) + " %, top " + text::num("%+.3f", e.height_above) + " m)";
  return e;
}

}  // namespace

double topHeight(const Segment& s) {
  if (!s.hidden() && std::isfinite(s.top.z())) return s.top.z();
  return footprint::valid(s.full_box) ? footprint::top(s.full_box) : s.full_box.center.z();
}

std::vector<BlockingEdge> blockingEdgesInto(int i, const Segments& segments, const OcclusionGraph& graph,
                                            const BlockingParams& params) {
  checkTarget(i, segments, graph);
  const int n = static_cast<int>(segments.size());
  const Corridor corridor = corridorOf(segments[i], params);
  std::vector<PairCheck> checks(n);
  std::vector<double> probability(n, 1.0);
  const std::vector<Alone> alone = params.model ? measureAlone(segments, params) : std::vector<Alone>();
  for (int j = 0; j < n; ++j) {
    if (j == i) continue;
    checks[j] = checkPair(j, i, segments, graph, corridor, params);
    if (params.model && checks[j].candidate())
      probability[j] = params.model->probability(featuresOf(checks[j], j, i, segments, alone, params));
  }
  auto learned = [&](BlockingEdge e) {
    e.strength = probability[e.blocker];
    e.evidence += " [learned: blocks with probability " + text::num("%.2f", e.strength) + "]";
    return e;
  };

  std::vector<BlockingEdge> out;
  for (const auto& g : graph.edges) {
    if (g.occludee != i || g.occluder == i) continue;
    const PairCheck& c = checks[g.occluder];
    if (params.model) {
      if (probability[g.occluder] >= params.min_probability) out.push_back(learned(occlusionEdge(g, segments)));
    } else if (!(c.over_points >= 0 && c.over_points < params.min_over_points)) {
      out.push_back(occlusionEdge(g, segments));
    }
  }
  if (corridor.area_m2 <= 0 && !params.model) return out;
  for (int j = 0; j < n; ++j) {
    if (j == i) continue;
    const PairCheck& c = checks[j];
    const bool by_box = c.box_valid && c.box_rise > 0 && c.box_overlap >= params.min_box_overlap && c.box_trusted;
    // An accepted pair without an occlusion edge blocks through the corridor.
    if (params.model) {
      if (c.candidate() && !c.occlusion && probability[j] >= params.min_probability)
        out.push_back(learned(corridorEdge(j, i, c, by_box, segments)));
      continue;
    }
    const bool by_points = c.corridor_points >= params.min_corridor_points &&
                           c.corridor_points >= params.min_corridor_fraction * static_cast<double>(segments[j].points.size());
    if (by_points || by_box) out.push_back(corridorEdge(j, i, c, by_box, segments));
  }
  return out;
}

BlockingRelation::BlockingRelation(int target, const Segments& segments, const OcclusionGraph& graph,
                                   const BlockingParams& params)
    : target_(target) {
  const int n = static_cast<int>(segments.size());
  if (target < 0 || target >= n) throw std::invalid_argument("target segment " + std::to_string(target) + " does not exist");
  checkIndices(segments, graph);

  // Everything that blocks the target, or blocks a blocker: breadth first from the target.
  std::vector<char> reached(n, 0);
  reached[target] = 1;
  std::deque<int> queue{target};
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    for (auto& e : blockingEdgesInto(i, segments, graph, params)) {
      if (!reached[e.blocker]) {
        reached[e.blocker] = 1;
        queue.push_back(e.blocker);
      }
      edges_.push_back(std::move(e));
    }
  }

  // Break cycles: find one (depth first, in index order, so always the same one), drop the
  // pair of its segments with the weakest evidence, repeat until none is left.
  for (;;) {
    std::vector<std::vector<int>> next(n);  // blocker -> blocked, active edges
    for (const auto& e : edges_)
      if (!e.cycle_broken) next[e.blocker].push_back(e.blocked);
    for (auto& v : next) {
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
    }
    std::vector<int> colour(n, 0), stack, cycle;
    std::function<bool(int)> visit = [&](int u) {
      colour[u] = 1;
      stack.push_back(u);
      for (int v : next[u]) {
        if (colour[v] == 1) {
          cycle.assign(std::find(stack.begin(), stack.end(), v), stack.end());
          return true;
        }
        if (colour[v] == 0 && visit(v)) return true;
      }
      colour[u] = 2;
      stack.pop_back();
      return false;
    };
    bool found = false;
    for (int u = 0; u < n && !found; ++u)
      if (reached[u] && colour[u] == 0) found = visit(u);
    if (!found) break;

    // The weakest pair (a -> b) along the cycle; a pair's evidence is its strongest edge.
    auto pairKey = [&](int a, int b) {
      std::tuple<int, double> best{-1, -1.0};
      for (const auto& e : edges_)
        if (!e.cycle_broken && e.blocker == a && e.blocked == b)
          best = std::max(best, std::tuple<int, double>{category(e), e.strength});
      return best;
    };
    int drop = 0;
    for (std::size_t k = 1; k < cycle.size(); ++k) {
      const auto key = pairKey(cycle[k], cycle[(k + 1) % cycle.size()]);
      const auto old = pairKey(cycle[drop], cycle[(drop + 1) % cycle.size()]);
      if (key < old) drop = static_cast<int>(k);  // ties keep the first: the lowest start index
    }
    const int a = cycle[drop], b = cycle[(drop + 1) % cycle.size()];
    std::string kinds;
    for (auto& e : edges_)
      if (!e.cycle_broken && e.blocker == a && e.blocked == b) {
        e.cycle_broken = true;
        e.evidence += " [cycle broken: dropped]";
        kinds += std::string(kinds.empty() ? "" : "+") + toString(e.reason) + (e.ambiguous ? " (ambiguous)" : "");
      }
    std::string ring;
    for (int c : cycle) ring += std::to_string(c) + " -> ";
    ring += std::to_string(cycle.front());
    cycle_notes_.push_back("cycle " + ring + ": dropped " + std::to_string(a) + " -> " + std::to_string(b) + " (" +
                           kinds + "), the weakest evidence in it");
  }

  // Blockers are what still reaches the target through active edges.
  std::vector<char> blocks(n, 0);
  blocks[target] = 1;
  queue.assign(1, target);
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    for (const auto& e : edges_)
      if (!e.cycle_broken && e.blocked == i && !blocks[e.blocker]) {
        blocks[e.blocker] = 1;
        queue.push_back(e.blocker);
      }
  }
  for (int i = 0; i < n; ++i) {
    if (i != target && blocks[i]) blockers_.push_back(i);
    if (i != target && reached[i] && !blocks[i])
      cycle_notes_.push_back(text::segment(segments, i) + " no longer blocks the target once its cycle is broken");
  }
  // Keep edges among the target and its blockers; dropped ones stay as evidence.
  edges_.erase(std::remove_if(edges_.begin(), edges_.end(),
                              [&](const BlockingEdge& e) { return !e.cycle_broken && !(blocks[e.blocker] && blocks[e.blocked]); }),
               edges_.end());
}

std::vector<int> BlockingRelation::blockersOf(int i) const {
  std::vector<int> out;
  for (const auto& e : edges_)
    if (!e.cycle_broken && e.blocked == i) out.push_back(e.blocker);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

int BlockingRelation::stepsToTarget(int i) const {
  if (i == target_) return 0;
  std::vector<std::pair<int, int>> frontier{{target_, 0}};
  std::vector<int> seen{target_};
  for (std::size_t k = 0; k < frontier.size(); ++k) {
    const auto [node, steps] = frontier[k];
    for (int b : blockersOf(node)) {
      if (b == i) return steps + 1;
      if (std::find(seen.begin(), seen.end(), b) == seen.end()) {
        seen.push_back(b);
        frontier.push_back({b, steps + 1});
      }
    }
  }
  return -1;
}

int BlockingRelation::occludedTargetPx(int i) const {
  int px = 0;
  for (const auto& e : edges_)
    if (!e.cycle_broken && e.blocker == i && e.blocked == target_ && e.reason == BlockReason::Occlusion)
      px = std::max(px, e.overlap_px);
  return px;
}

}  // namespace pilepick
