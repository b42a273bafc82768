#include "pair_check.h"

#include "pilepick/decision/grasp_ways.h"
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

// A seen point counts as above or below a fitted shape beyond this (m): the fit's own
// error on a true-mask segment is about 2 mm.
constexpr double kSeenMargin = 0.004;
// One fitted shape above another: the truth's own 2 mm, a shape beside the other counted as
// up at its height within 1 cm of its top, looked for up to 4 cm from its footprint.
constexpr double kShapeMargin = 0.002;
constexpr double kShapeElevated = 0.01;
constexpr double kShapeReach = 0.04;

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

std::vector<double> featuresOf(const PairCheck& c, int j, int i, const Segments& segments, const std::vector<Alone>& alone,
                               const BlockingParams& params) {
  const Segment& b = segments[j];
  const Segment& t = segments[i];
  const Alone& b_alone = alone[j];
  const Alone& t_alone = alone[i];
  // Who is in the way of whose grasps: what lies on the blocked object stops its fingers.
  const GraspWays* ways = params.grasp_ways;
  const bool ways_known = ways && static_cast<int>(ways->graspable.size()) == static_cast<int>(segments.size());
  auto share = [](double part, double whole) { return whole > 0 ? part / whole : 0.0; };
  // The class meshes fitted to both: does the blocker's shape lie on the blocked one's?
  const ShapeFits* fits = params.shape_fits;
  const bool fits_known = fits && fits->fits.size() == segments.size() && fits->blockers.size() == segments.size() &&
                          fits->clear_blockers.size() == segments.size();
  const bool fitted = fits_known && fits->fits[i].fitted && fits->fits[j].fitted;
  // The seen points against the other's fitted shape: they are what the camera saw, while
  // a fitted shape may sit on a few wrong points.
  const bool t_fitted = fits_known && fits->fits[i].fitted;
  const bool b_fitted = fits_known && fits->fits[j].fitted;
  const bool heights_known = fits_known && fits->heights.size() == segments.size();
  const bool t_heights = t_fitted && heights_known;
  const PointsAgainstShape b_on_t = t_heights ? pointsAgainst(fits->heights[i], b.points, kSeenMargin) : PointsAgainstShape{};
  const PointsAgainstShape t_on_b =
      b_fitted && heights_known ? pointsAgainst(fits->heights[j], t.points, kSeenMargin) : PointsAgainstShape{};
  // The two fitted shapes cell by cell: how much of the one rises above the other, and when
  // none does, how near it comes at the other's height.
  const bool both_heights = fitted && heights_known;
  const ShapeOverShape far{0, 0, kShapeReach};
  const ShapeOverShape b_over_t =
      both_heights ? shapeOverShape(fits->heights[j], fits->heights[i], kShapeMargin, kShapeElevated, kShapeReach) : far;
  const ShapeOverShape t_over_b =
      both_heights ? shapeOverShape(fits->heights[i], fits->heights[j], kShapeMargin, kShapeElevated, kShapeReach) : far;
  const ShapeFit no_fit;
  const ShapeFit& fit_t = fits_known ? fits->fits[i] : no_fit;
  const ShapeFit& fit_b = fits_known ? fits->fits[j] : no_fit;
  auto listed = [](const std::vector<int>& v, int k) { return std::find(v.begin(), v.end(), k) != v.end(); };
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
  const auto& t_class = t_alone.class_sides;
  const auto& b_class = b_alone.class_sides;
  // Something resting on the blocked object is seen no lower than about its top; a
  // neighbour standing beside it shows its side further down.
  const double t_top = topHeight(t);
  const double b_low = std::isfinite(b_alone.lowest_seen) ? b_alone.lowest_seen : t_top;
  const double low_above = b.hidden() ? 0.0 : std::clamp(finiteOr(b_low - t_top, 0.0), -0.3, 0.3);
  const bool over = c.over_points > 0;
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
          share(o.overlap_px, double(t_alone.full_px)),
          share(o.overlap_px, double(b_alone.full_px)),
          seenShare(t),
          seenShare(b),
          t_sides[0], t_sides[1], t_sides[2],
          b_sides[0], b_sides[1], b_sides[2],
          rise,
          c.over_points > 0 ? rise - b_sides[0] : 0.0,
          over ? std::clamp(c.over_rise_low, -0.3, 0.3) : 0.0,
          over ? std::clamp(c.over_rise_high, -0.3, 0.3) : 0.0,
          low_above,
          t_alone.standing,
          b_alone.standing,
          t_class[0], t_class[1], t_class[2],
          b_class[0], b_class[1], b_class[2],
          t_class[2] > 0 && b_class[2] > 0 ? 1.0 : 0.0,
          ways_known ? 1.0 : 0.0,
          ways_known ? ways->in_way[i][j] : 0.0,
          ways_known ? ways->in_way[j][i] : 0.0,
          ways_known && ways->graspable[i] ? 1.0 : 0.0,
          ways_known && ways->graspable[j] ? 1.0 : 0.0,
          fitted ? 1.0 : 0.0,
          fitted && listed(fits->blockers[i], j) ? 1.0 : 0.0,
          fitted && listed(fits->clear_blockers[i], j) ? 1.0 : 0.0,
          fitted && listed(fits->blockers[j], i) ? 1.0 : 0.0,
          fitted ? std::min(1e3 * std::max(fit_t.residual, fit_b.residual), 25.0) : 0.0,
          fitted ? std::max(fit_t.in_front, fit_b.in_front) : 0.0,
          fitted ? std::max(fit_t.outside_mask, fit_b.outside_mask) : 0.0,
          t_heights ? 1.0 : 0.0,
          std::log1p(b_on_t.above),
          share(b_on_t.above, points),
          share(b_on_t.below, points),
          share(t_on_b.above, double(t.points.size())),
          t_fitted ? std::min(1e3 * fit_t.residual, 25.0) : 0.0,
          b_fitted ? std::min(1e3 * fit_b.residual, 25.0) : 0.0,
          std::log1p(b_over_t.above),
          share(b_over_t.above, b_over_t.upper_cells),
          std::log1p(t_over_b.above),
          1e3 * b_over_t.nearest,
          1e3 * t_over_b.nearest};
}

}  // namespace pair_check

const std::vector<std::string>& blockingFeatureNames() {
  static const std::vector<std::string> names{
      "occlusion",        "occlusion_ambiguous", "log_overlap_px",     "blocker_front_share", "blocked_front_share",
      "depth_gap",        "depth_gap_known",     "reverse_occlusion",  "reverse_ambiguous",   "reverse_front_share",
      "log_over_points",  "over_points_known",   "over_share",         "log_corridor_points", "corridor_share",
      "box_overlap",      "box_rise",            "box_trusted",        "height_above",        "blocked_hidden_fraction",
      "blocker_hidden_fraction", "blocked_hidden", "blocker_hidden",   "blocked_score",       "blocker_score",
      "log_blocked_area", "log_blocker_area", "overlap_share_of_blocked", "overlap_share_of_blocker",
      "blocked_seen_share", "blocker_seen_share", "blocked_side_0", "blocked_side_1", "blocked_side_2",
      "blocker_side_0",   "blocker_side_1",   "blocker_side_2",   "over_rise",          "over_rise_beyond_thickness",
      "over_rise_low",    "over_rise_high",   "blocker_lowest_above_blocked_top", "blocked_standing", "blocker_standing",
      "blocked_class_side_0", "blocked_class_side_1", "blocked_class_side_2",
      "blocker_class_side_0", "blocker_class_side_1", "blocker_class_side_2", "class_sides_known",
      "grasp_ways_known", "blocker_in_way_of_blocked_grasps", "blocked_in_way_of_blocker_grasps", "blocked_graspable",
      "blocker_graspable", "shapes_fitted", "fitted_blocker_above", "fitted_blocker_clear_above", "fitted_blocked_above",
      "fit_residual_mm", "fit_in_front", "fit_outside_mask", "blocked_shape_fitted", "log_blocker_seen_above_fitted_blocked",
      "blocker_seen_above_fitted_blocked", "blocker_seen_below_fitted_blocked", "blocked_seen_above_fitted_blocker",
      "blocked_fit_residual_mm", "blocker_fit_residual_mm", "log_fitted_blocker_cells_above",
      "fitted_blocker_cells_above_share", "log_fitted_blocked_cells_above", "fitted_blocker_near_mm",
      "fitted_blocked_near_mm"};
  return names;
}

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
