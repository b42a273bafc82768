#include "pilepick/decision/blocking.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

#include "footprint.h"
#include "pilepick/decision/blocking_model.h"
#include "text.h"

namespace pilepick {
namespace {

// The full box when fusion estimated one, else the box of the visible points.
const OrientedBox& extentBox(const Segment& s) { return footprint::valid(s.full_box) ? s.full_box : s.box; }

void checkIndices(const Segments& segments, const OcclusionGraph& graph) {
  const int n = static_cast<int>(segments.size());
  for (const auto& e : graph.edges)
    if (e.occluder < 0 || e.occluder >= n || e.occludee < 0 || e.occludee >= n)
      throw std::invalid_argument("occlusion graph edge " + std::to_string(e.occluder) + " -> " +
                                  std::to_string(e.occludee) + " names no segment (" + std::to_string(n) +
                                  " segments)");
}

bool covers(const OcclusionGraph& graph, int a, int b) {
  for (const auto& e : graph.edges)
    if (e.occluder == a && e.occludee == b && !e.ambiguous) return true;
  return false;
}

// Cycle-breaking order: ambiguous occlusion is the weakest evidence, then corridor, then
// occlusion; within a kind, the strength.
int category(const BlockingEdge& e) {
  if (e.reason == BlockReason::Corridor) return 1;
  return e.ambiguous ? 0 : 2;
}

// Visible points of `s` above height `floor` whose ground position lies in `area`.
int pointsOver(const Segment& s, const footprint::Polygon& area, double floor = -std::numeric_limits<double>::infinity()) {
  int n = 0;
  for (const auto& p : s.points)
    if (p.allFinite() && p.z() > floor && footprint::contains(area, p.head<2>().cast<double>())) ++n;
  return n;
}

const OcclusionEdge* graphEdge(const OcclusionGraph& graph, int from, int to) {
  for (const auto& e : graph.edges)
    if (e.occluder == from && e.occludee == to) return &e;
  return nullptr;
}

// Everything known about "j must go before i", measured once, judged by thresholds or a model.
struct PairCheck {
  const OcclusionEdge* occlusion = nullptr;  // j covers i in the graph
  const OcclusionEdge* reverse = nullptr;    // i covers j
  // Seen points of j over i's full-box footprint: none means j only hides i's side in the
  // image (a taller neighbour, seen at a slant), and lifting i does not move it. -1: unknown.
  int over_points = -1;
  double over_rise = 0;      // median height of those points above i's top (m)
  int corridor_points = 0;   // seen points of j above i's top inside its corridor
  double box_overlap = 0;    // j's full-box footprint over i's corridor, of the smaller one
  double box_rise = 0;       // how far j's full box rises above the corridor floor (m)
  bool box_valid = false;
  bool box_trusted = false;  // not under i by the graph
  double height_above = 0;   // j's top above the corridor's base (m)

  // Worth a learned judge's look: any evidence at all that the two touch from above.
  bool candidate() const { return occlusion || reverse || corridor_points > 0 || (box_valid && box_overlap > 0); }
};

// The lift corridor: the blocked segment's footprint extruded upwards above its top. A
// segment nothing of which is seen has no top of its own: whatever is seen over its
// footprint lies on it, so its corridor starts at the bottom of its full box.
struct Corridor {
  footprint::Polygon area;
  double area_m2 = 0;
  double base = 0, floor = 0;
};

Corridor corridorOf(const Segment& t, const BlockingParams& params) {
  Corridor c;
  c.area = footprint::ofBox(extentBox(t), params.corridor_margin);
  c.area_m2 = footprint::area(c.area);
  c.base = t.hidden() && footprint::valid(t.full_box) ? footprint::bottom(t.full_box) : topHeight(t);
  c.floor = c.base + params.height_tolerance;
  return c;
}

PairCheck checkPair(int j, int i, const Segments& segments, const OcclusionGraph& graph, const Corridor& corridor,
                    const BlockingParams& params) {
  PairCheck c;
  const Segment& b = segments[j];
  const Segment& t = segments[i];
  c.occlusion = graphEdge(graph, j, i);
  c.reverse = graphEdge(graph, i, j);
  if (!b.hidden() && !t.hidden() && footprint::valid(t.full_box)) {
    const footprint::Polygon area = footprint::ofBox(t.full_box, params.over_margin);
    const double top = topHeight(t);
    std::vector<double> rise;
    for (const auto& p : b.points)
      if (p.allFinite() && footprint::contains(area, p.head<2>().cast<double>())) rise.push_back(p.z() - top);
    c.over_points = static_cast<int>(rise.size());
    if (!rise.empty()) {
      std::nth_element(rise.begin(), rise.begin() + rise.size() / 2, rise.end());
      c.over_rise = rise[rise.size() / 2];
    }
  }
  if (corridor.area_m2 <= 0) return c;
  c.corridor_points = pointsOver(b, corridor.area, corridor.floor);
  // The full box catches the hidden part of an object lying across the target. It is not
  // trusted when the graph says the target covers it: then it lies below, and its box only
  // rises above the target's top elsewhere.
  const OrientedBox& bb = extentBox(b);
  const footprint::Polygon fb = footprint::ofBox(bb);
  const double smaller = std::min(footprint::area(fb), corridor.area_m2);
  if (smaller > 0) c.box_overlap = footprint::area(footprint::intersect(fb, corridor.area)) / smaller;
  c.box_valid = footprint::valid(bb);
  c.box_rise = c.box_valid ? footprint::top(bb) - corridor.floor : 0.0;
  c.box_trusted = !covers(graph, i, j);
  c.height_above = topHeight(b) - corridor.base;
  return c;
}

double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

// Footprint area of the seen points' box over that of the full box: near 1 when the whole
// object is in view, so any hidden part the full mask claims is doubtful.
double seenShare(const Segment& s) {
  if (!footprint::valid(s.full_box) || !footprint::valid(s.box)) return 0;
  const double full = footprint::area(footprint::ofBox(s.full_box));
  return full > 0 ? std::clamp(footprint::area(footprint::ofBox(s.box)) / full, 0.0, 3.0) : 0.0;
}

// The full box's sides, shortest first (m).
std::array<double, 3> sides(const Segment& s) {
  std::array<double, 3> d{s.full_box.size.x(), s.full_box.size.y(), s.full_box.size.z()};
  for (double& v : d) v = std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0;
  std::sort(d.begin(), d.end());
  return d;
}

std::vector<double> featuresOf(const PairCheck& c, const Segment& b, const Segment& t) {
  auto share = [](double part, double whole) { return whole > 0 ? part / whole : 0.0; };
  const OcclusionEdge none;
  const OcclusionEdge& o = c.occlusion ? *c.occlusion : none;
  const OcclusionEdge& r = c.reverse ? *c.reverse : none;
  const int points = static_cast<int>(b.points.size());
  const double t_area = footprint::valid(t.full_box) ? footprint::area(footprint::ofBox(t.full_box)) : 0.0;
  const double b_area = footprint::valid(b.full_box) ? footprint::area(footprint::ofBox(b.full_box)) : 0.0;
  const auto t_sides = sides(t), b_sides = sides(b);
  // What lies on the blocked object shows its top about its own thickness above the blocked
  // top; a taller neighbour standing beside it rises far more.
  const double rise = std::clamp(c.over_rise, -0.3, 0.3);
  return {c.occlusion ? 1.0 : 0.0,
          o.ambiguous ? 1.0 : 0.0,
          std::log1p(o.overlap_px),
          share(o.occluder_front_px, o.overlap_px),
          share(o.occludee_front_px, o.overlap_px),
          std::clamp(finiteOr(o.depth_gap, 0.0), -0.2, 0.2),
          c.occlusion && std::isfinite(o.depth_gap) ? 1.0 : 0.0,
          c.reverse ? 1.0 : 0.0,
          r.ambiguous ? 1.0 : 0.0,
          share(r.occluder_front_px, r.overlap_px),
          c.over_points >= 0 ? std::log1p(c.over_points) : 0.0,
          c.over_points >= 0 ? 1.0 : 0.0,
          share(std::max(c.over_points, 0), points),
          std::log1p(c.corridor_points),
          share(c.corridor_points, points),
          c.box_overlap,
          std::clamp(c.box_rise, -0.3, 0.3),
          c.box_trusted ? 1.0 : 0.0,
          std::clamp(finiteOr(c.height_above, 0.0), -0.3, 0.3),
          t.hidden_fraction,
          b.hidden_fraction,
          t.hidden() ? 1.0 : 0.0,
          b.hidden() ? 1.0 : 0.0,
          t.score,
          b.score,
          std::log1p(1e4 * t_area),
          std::log1p(1e4 * b_area),
          share(o.overlap_px, double(countPixels(t.full))),
          share(o.overlap_px, double(countPixels(b.full))),
          seenShare(t),
          seenShare(b),
          t_sides[0], t_sides[1], t_sides[2],
          b_sides[0], b_sides[1], b_sides[2],
          rise,
          c.over_points > 0 ? rise - b_sides[0] : 0.0};
}

void checkTarget(int i, const Segments& segments, const OcclusionGraph& graph) {
  if (i < 0 || i >= static_cast<int>(segments.size())) throw std::invalid_argument("segment " + std::to_string(i) + " does not exist");
  checkIndices(segments, graph);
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

const std::vector<std::string>& blockingFeatureNames() {
  static const std::vector<std::string> names{
      "occlusion",        "occlusion_ambiguous", "log_overlap_px",     "blocker_front_share", "blocked_front_share",
      "depth_gap",        "depth_gap_known",     "reverse_occlusion",  "reverse_ambiguous",   "reverse_front_share",
      "log_over_points",  "over_points_known",   "over_share",         "log_corridor_points", "corridor_share",
      "box_overlap",      "box_rise",            "box_trusted",        "height_above",        "blocked_hidden_fraction",
      "blocker_hidden_fraction", "blocked_hidden", "blocker_hidden",   "blocked_score",       "blocker_score",
      "log_blocked_area", "log_blocker_area", "overlap_share_of_blocked", "overlap_share_of_blocker",
      "blocked_seen_share", "blocker_seen_share", "blocked_side_0", "blocked_side_1", "blocked_side_2",
      "blocker_side_0",   "blocker_side_1",   "blocker_side_2",   "over_rise",          "over_rise_beyond_thickness"};
  return names;
}

std::vector<BlockingPair> blockingCandidatesInto(int i, const Segments& segments, const OcclusionGraph& graph,
                                                 const BlockingParams& params) {
  checkTarget(i, segments, graph);
  const Corridor corridor = corridorOf(segments[i], params);
  std::vector<BlockingPair> out;
  for (int j = 0; j < static_cast<int>(segments.size()); ++j) {
    if (j == i) continue;
    const PairCheck c = checkPair(j, i, segments, graph, corridor, params);
    if (!c.candidate()) continue;
    out.push_back({j, i, featuresOf(c, segments[j], segments[i])});
  }
  return out;
}

std::vector<BlockingEdge> blockingEdgesInto(int i, const Segments& segments, const OcclusionGraph& graph,
                                            const BlockingParams& params) {
  checkTarget(i, segments, graph);
  const int n = static_cast<int>(segments.size());
  const Corridor corridor = corridorOf(segments[i], params);
  std::vector<PairCheck> checks(n);
  std::vector<double> probability(n, 1.0);
  for (int j = 0; j < n; ++j) {
    if (j == i) continue;
    checks[j] = checkPair(j, i, segments, graph, corridor, params);
    if (params.model && checks[j].candidate())
      probability[j] = params.model->probability(featuresOf(checks[j], segments[j], segments[i]));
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
