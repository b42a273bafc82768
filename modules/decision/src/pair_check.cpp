#include "pair_check.h"

#include "pair_features.h"
#include "pilepick/decision/shape_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pilepick {
namespace pair_check {
namespace {

// The full box when fusion estimated one, else the box of the visible points.
const OrientedBox& extentBox(const Segment& s) { return footprint::valid(s.full_box) ? s.full_box : s.box; }

bool covers(const OcclusionGraph& graph, int a, int b) {
  for (const auto& e : graph.edges)
    if (e.occluder == a && e.occludee == b && !e.ambiguous) return true;
  return false;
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

std::array<double, 3> classSides(const Segment& s, const BlockingParams& params) {
  const auto it = params.class_size.find(s.class_id);
  if (it == params.class_size.end() || !it->second.allFinite()) return {0, 0, 0};
  std::array<double, 3> d{std::abs(it->second.x()), std::abs(it->second.y()), std::abs(it->second.z())};
  for (double& v : d) v = std::min(v, 1.0);
  std::sort(d.begin(), d.end());
  return d;
}

double lowestSeen(const Segment& s) {
  double low = std::numeric_limits<double>::infinity();
  for (const auto& p : s.points)
    if (p.allFinite()) low = std::min(low, double(p.z()));
  return low;
}

// How high the segment's top stands over the bottom of its full box: about its own height
// on the floor, more when it rests on others.
double standing(const Segment& s) {
  if (!footprint::valid(s.full_box)) return 0;
  return std::clamp(finiteOr(topHeight(s) - footprint::bottom(s.full_box), 0.0), 0.0, 0.5);
}

}  // namespace

void checkIndices(const Segments& segments, const OcclusionGraph& graph) {
  const int n = static_cast<int>(segments.size());
  for (const auto& e : graph.edges)
    if (e.occluder < 0 || e.occluder >= n || e.occludee < 0 || e.occludee >= n)
      throw std::invalid_argument("occlusion graph edge " + std::to_string(e.occluder) + " -> " +
                                  std::to_string(e.occludee) + " names no segment (" + std::to_string(n) +
                                  " segments)");
}

std::vector<Alone> measureAlone(const Segments& segments, const BlockingParams& params) {
  std::vector<Alone> out;
  out.reserve(segments.size());
  for (const auto& s : segments) out.push_back({countPixels(s.full), lowestSeen(s), standing(s), classSides(s, params)});
  return out;
}

void checkTarget(int i, const Segments& segments, const OcclusionGraph& graph) {
  if (i < 0 || i >= static_cast<int>(segments.size())) throw std::invalid_argument("segment " + std::to_string(i) + " does not exist");
  checkIndices(segments, graph);
}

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
      std::sort(rise.begin(), rise.end());
      c.over_rise = rise[rise.size() / 2];
      c.over_rise_low = rise[rise.size() / 10];
      c.over_rise_high = rise[rise.size() * 9 / 10];
    }
  }
  if (corridor.area_m2 > 0) {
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
  }
  // A long object leaning onto the end of another can leave their masks and boxes apart,
  // cut short where each is hidden; the class shapes fitted to both still meet. Looked at
  // only when nothing else makes the pair a candidate: the judge measures the shapes anyway.
  const ShapeFits* fits = params.shape_fits;
  if (!c.candidate() && fits && fits->heights.size() == segments.size() && !fits->heights[j].empty() &&
      !fits->heights[i].empty())
    c.shapes_near = shapeOverShape(fits->heights[j], fits->heights[i], kShapeMargin, kShapeElevated, kShapesNear).nearest <
                    kShapesNear;
  return c;
}

}  // namespace pair_check

std::vector<BlockingPair> blockingCandidates(const Segments& segments, const OcclusionGraph& graph, const BlockingParams& params) {
  pair_check::checkIndices(segments, graph);
  const std::vector<pair_check::Alone> alone = pair_check::measureAlone(segments, params);
  std::vector<BlockingPair> out;
  for (int i = 0; i < static_cast<int>(segments.size()); ++i) {
    const pair_check::Corridor corridor = pair_check::corridorOf(segments[i], params);
    for (int j = 0; j < static_cast<int>(segments.size()); ++j) {
      if (j == i) continue;
      const pair_check::PairCheck c = pair_check::checkPair(j, i, segments, graph, corridor, params);
      if (c.candidate()) out.push_back({j, i, pair_check::featuresOf(c, j, i, segments, alone, params)});
    }
  }
  return out;
}

}  // namespace pilepick
