#include "pair_features.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "measurements.h"
#include "pilepick/decision/grasp_ways.h"
#include "pilepick/decision/shape_fit.h"

namespace pilepick {
namespace pair_check {
namespace {

// A seen point counts as above or below a fitted shape beyond this (m): the fit's own
// error on a true-mask segment is about 2 mm.
constexpr double kSeenMargin = 0.004;
// How far from its footprint (m) one fitted shape is looked for beside another.
constexpr double kShapeReach = 0.04;

const OcclusionEdge kNoEdge{};
const ShapeFit kNoFit{};

double share(double part, double whole) { return whole > 0 ? part / whole : 0.0; }

bool listed(const std::vector<int>& v, int k) { return std::find(v.begin(), v.end(), k) != v.end(); }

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

double footprintArea(const Segment& s) { return footprint::valid(s.full_box) ? footprint::area(footprint::ofBox(s.full_box)) : 0.0; }

// Heights (m) of one object over another: past 30 cm they say no more than 30 cm does.
double clampRise(double v) { return std::clamp(v, -0.3, 0.3); }

// How far the lowest seen point of b lies above t's top (m).
double lowestAboveTop(const Segment& b, const Alone& b_alone, const Segment& t) {
  const double t_top = topHeight(t);
  const double b_low = std::isfinite(b_alone.lowest_seen) ? b_alone.lowest_seen : t_top;
  return b.hidden() ? 0.0 : clampRise(finiteOr(b_low - t_top, 0.0));
}

// What the measurements of "j must go before i" are read from, worked out once per pair:
// several measurements share one comparison of points or fitted shapes.
struct PairView {
  PairView(const PairCheck& check, int j, int i, const Segments& segments, const std::vector<Alone>& alone,
           const BlockingParams& params);

  const PairCheck& c;
  const Segment& b;  // the blocker, j
  const Segment& t;  // the blocked, i
  const Alone& b_alone;
  const Alone& t_alone;
  const OcclusionEdge& o;  // j covers i, or no edge
  const OcclusionEdge& r;  // i covers j, or no edge
  // Who is in the way of whose grasps: what lies on the blocked object stops its fingers.
  const GraspWays* ways;
  bool ways_known;
  // The class meshes fitted to both: does the blocker's shape lie on the blocked one's?
  const ShapeFits* fits;
  bool fits_known, fitted, t_fitted, b_fitted, heights_known, t_heights;
  const ShapeFit& fit_t;
  const ShapeFit& fit_b;
  // The seen points against the other's fitted shape: they are what the camera saw, while
  // a fitted shape may sit on a few wrong points.
  PointsAgainstShape b_on_t, t_on_b;
  // The two fitted shapes cell by cell: how much of the one rises above the other, and when
  // none does, how near it comes at the other's height.
  ShapeOverShape b_over_t, t_over_b;
  int points;  // the blocker's seen points
  double t_area, b_area;
  std::array<double, 3> t_sides, b_sides;
  // What lies on the blocked object shows its top about its own thickness above the blocked
  // top; a taller neighbour standing beside it rises far more.
  double rise;
  // Something resting on the blocked object is seen no lower than about its top; a
  // neighbour standing beside it shows its side further down.
  double low_above;
  bool over;  // some of the blocker's seen points lie over the blocked one's footprint
  int i, j;
};

PairView::PairView(const PairCheck& check, int blocker, int blocked, const Segments& segments, const std::vector<Alone>& alone,
                   const BlockingParams& params)
    : c(check),
      b(segments[blocker]),
      t(segments[blocked]),
      b_alone(alone[blocker]),
      t_alone(alone[blocked]),
      o(check.occlusion ? *check.occlusion : kNoEdge),
      r(check.reverse ? *check.reverse : kNoEdge),
      ways(params.grasp_ways),
      ways_known(ways && static_cast<int>(ways->graspable.size()) == static_cast<int>(segments.size())),
      fits(params.shape_fits),
      fits_known(fits && fits->fits.size() == segments.size() && fits->blockers.size() == segments.size() &&
                 fits->clear_blockers.size() == segments.size()),
      fitted(fits_known && fits->fits[blocked].fitted && fits->fits[blocker].fitted),
      t_fitted(fits_known && fits->fits[blocked].fitted),
      b_fitted(fits_known && fits->fits[blocker].fitted),
      heights_known(fits_known && fits->heights.size() == segments.size()),
      t_heights(t_fitted && heights_known),
      fit_t(fits_known ? fits->fits[blocked] : kNoFit),
      fit_b(fits_known ? fits->fits[blocker] : kNoFit),
      b_on_t(t_heights ? pointsAgainst(fits->heights[blocked], b.points, kSeenMargin) : PointsAgainstShape{}),
      t_on_b(b_fitted && heights_known ? pointsAgainst(fits->heights[blocker], t.points, kSeenMargin) : PointsAgainstShape{}),
      b_over_t(fitted && heights_known
                   ? shapeOverShape(fits->heights[blocker], fits->heights[blocked], kShapeMargin, kShapeElevated, kShapeReach)
                   : ShapeOverShape{0, 0, kShapeReach}),
      t_over_b(fitted && heights_known
                   ? shapeOverShape(fits->heights[blocked], fits->heights[blocker], kShapeMargin, kShapeElevated, kShapeReach)
                   : ShapeOverShape{0, 0, kShapeReach}),
      points(static_cast<int>(b.points.size())),
      t_area(footprintArea(t)),
      b_area(footprintArea(b)),
      t_sides(sides(t)),
      b_sides(sides(b)),
      rise(clampRise(check.over_rise)),
      low_above(lowestAboveTop(b, b_alone, t)),
      over(check.over_points > 0),
      i(blocked),
      j(blocker) {}

double flag(bool v) { return v ? 1.0 : 0.0; }
// A fit's RMS residual in millimetres, capped: a fit off by centimetres is simply a bad one.
double residualMm(double residual) { return std::min(1e3 * residual, 25.0); }

using View = const PairView&;

// The judge's measurements, in the order of its inputs. A new one goes at the end; one whose
// meaning changes under its name needs kBlockingFeatureSchema raised, so that judges trained
// on the old meaning are refused instead of misread.
const measurements::Measurement<PairView> kMeasurements[] = {
    {"occlusion", [](View v) { return flag(v.c.occlusion); }},
    {"occlusion_ambiguous", [](View v) { return flag(v.o.ambiguous); }},
    {"log_overlap_px", [](View v) { return std::log1p(v.o.overlap_px); }},
    {"blocker_front_share", [](View v) { return share(v.o.occluder_front_px, v.o.overlap_px); }},
    {"blocked_front_share", [](View v) { return share(v.o.occludee_front_px, v.o.overlap_px); }},
    {"depth_gap", [](View v) { return std::clamp(finiteOr(v.o.depth_gap, 0.0), -0.2, 0.2); }},
    {"depth_gap_known", [](View v) { return flag(v.c.occlusion && std::isfinite(v.o.depth_gap)); }},
    {"reverse_occlusion", [](View v) { return flag(v.c.reverse); }},
    {"reverse_ambiguous", [](View v) { return flag(v.r.ambiguous); }},
    {"reverse_front_share", [](View v) { return share(v.r.occluder_front_px, v.r.overlap_px); }},
    {"log_over_points", [](View v) { return v.c.over_points >= 0 ? std::log1p(v.c.over_points) : 0.0; }},
    {"over_points_known", [](View v) { return flag(v.c.over_points >= 0); }},
    {"over_share", [](View v) { return share(std::max(v.c.over_points, 0), v.points); }},
    {"log_corridor_points", [](View v) { return std::log1p(v.c.corridor_points); }},
    {"corridor_share", [](View v) { return share(v.c.corridor_points, v.points); }},
    {"box_overlap", [](View v) { return v.c.box_overlap; }},
    {"box_rise", [](View v) { return clampRise(v.c.box_rise); }},
    {"box_trusted", [](View v) { return flag(v.c.box_trusted); }},
    {"height_above", [](View v) { return clampRise(finiteOr(v.c.height_above, 0.0)); }},
    {"blocked_hidden_fraction", [](View v) { return double(v.t.hidden_fraction); }},
    {"blocker_hidden_fraction", [](View v) { return double(v.b.hidden_fraction); }},
    {"blocked_hidden", [](View v) { return flag(v.t.hidden()); }},
    {"blocker_hidden", [](View v) { return flag(v.b.hidden()); }},
    {"blocked_score", [](View v) { return double(v.t.score); }},
    {"blocker_score", [](View v) { return double(v.b.score); }},
    {"log_blocked_area", [](View v) { return std::log1p(1e4 * v.t_area); }},
    {"log_blocker_area", [](View v) { return std::log1p(1e4 * v.b_area); }},
    {"overlap_share_of_blocked", [](View v) { return share(v.o.overlap_px, double(v.t_alone.full_px)); }},
    {"overlap_share_of_blocker", [](View v) { return share(v.o.overlap_px, double(v.b_alone.full_px)); }},
    {"blocked_seen_share", [](View v) { return seenShare(v.t); }},
    {"blocker_seen_share", [](View v) { return seenShare(v.b); }},
    {"blocked_side_0", [](View v) { return v.t_sides[0]; }},
    {"blocked_side_1", [](View v) { return v.t_sides[1]; }},
    {"blocked_side_2", [](View v) { return v.t_sides[2]; }},
    {"blocker_side_0", [](View v) { return v.b_sides[0]; }},
    {"blocker_side_1", [](View v) { return v.b_sides[1]; }},
    {"blocker_side_2", [](View v) { return v.b_sides[2]; }},
    {"over_rise", [](View v) { return v.rise; }},
    {"over_rise_beyond_thickness", [](View v) { return v.over ? v.rise - v.b_sides[0] : 0.0; }},
    {"over_rise_low", [](View v) { return v.over ? clampRise(v.c.over_rise_low) : 0.0; }},
    {"over_rise_high", [](View v) { return v.over ? clampRise(v.c.over_rise_high) : 0.0; }},
    {"blocker_lowest_above_blocked_top", [](View v) { return v.low_above; }},
    {"blocked_standing", [](View v) { return v.t_alone.standing; }},
    {"blocker_standing", [](View v) { return v.b_alone.standing; }},
    {"blocked_class_side_0", [](View v) { return v.t_alone.class_sides[0]; }},
    {"blocked_class_side_1", [](View v) { return v.t_alone.class_sides[1]; }},
    {"blocked_class_side_2", [](View v) { return v.t_alone.class_sides[2]; }},
    {"blocker_class_side_0", [](View v) { return v.b_alone.class_sides[0]; }},
    {"blocker_class_side_1", [](View v) { return v.b_alone.class_sides[1]; }},
    {"blocker_class_side_2", [](View v) { return v.b_alone.class_sides[2]; }},
    {"class_sides_known", [](View v) { return flag(v.t_alone.class_sides[2] > 0 && v.b_alone.class_sides[2] > 0); }},
    {"grasp_ways_known", [](View v) { return flag(v.ways_known); }},
    {"blocker_in_way_of_blocked_grasps", [](View v) { return v.ways_known ? v.ways->in_way[v.i][v.j] : 0.0; }},
    {"blocked_in_way_of_blocker_grasps", [](View v) { return v.ways_known ? v.ways->in_way[v.j][v.i] : 0.0; }},
    {"blocked_graspable", [](View v) { return flag(v.ways_known && v.ways->graspable[v.i]); }},
    {"blocker_graspable", [](View v) { return flag(v.ways_known && v.ways->graspable[v.j]); }},
    {"shapes_fitted", [](View v) { return flag(v.fitted); }},
    {"fitted_blocker_above", [](View v) { return flag(v.fitted && listed(v.fits->blockers[v.i], v.j)); }},
    {"fitted_blocker_clear_above", [](View v) { return flag(v.fitted && listed(v.fits->clear_blockers[v.i], v.j)); }},
    {"fitted_blocked_above", [](View v) { return flag(v.fitted && listed(v.fits->blockers[v.j], v.i)); }},
    {"fit_residual_mm", [](View v) { return v.fitted ? residualMm(std::max(v.fit_t.residual, v.fit_b.residual)) : 0.0; }},
    {"fit_in_front", [](View v) { return v.fitted ? std::max(v.fit_t.in_front, v.fit_b.in_front) : 0.0; }},
    {"fit_outside_mask", [](View v) { return v.fitted ? std::max(v.fit_t.outside_mask, v.fit_b.outside_mask) : 0.0; }},
    {"blocked_shape_fitted", [](View v) { return flag(v.t_heights); }},
    {"log_blocker_seen_above_fitted_blocked", [](View v) { return std::log1p(v.b_on_t.above); }},
    {"blocker_seen_above_fitted_blocked", [](View v) { return share(v.b_on_t.above, v.points); }},
    {"blocker_seen_below_fitted_blocked", [](View v) { return share(v.b_on_t.below, v.points); }},
    {"blocked_seen_above_fitted_blocker", [](View v) { return share(v.t_on_b.above, double(v.t.points.size())); }},
    {"blocked_fit_residual_mm", [](View v) { return v.t_fitted ? residualMm(v.fit_t.residual) : 0.0; }},
    {"blocker_fit_residual_mm", [](View v) { return v.b_fitted ? residualMm(v.fit_b.residual) : 0.0; }},
    {"log_fitted_blocker_cells_above", [](View v) { return std::log1p(v.b_over_t.above); }},
    {"fitted_blocker_cells_above_share", [](View v) { return share(v.b_over_t.above, v.b_over_t.upper_cells); }},
    {"log_fitted_blocked_cells_above", [](View v) { return std::log1p(v.t_over_b.above); }},
    {"fitted_blocker_near_mm", [](View v) { return 1e3 * v.b_over_t.nearest; }},
    {"fitted_blocked_near_mm", [](View v) { return 1e3 * v.t_over_b.nearest; }},
};

}  // namespace

std::vector<double> featuresOf(const PairCheck& c, int j, int i, const Segments& segments, const std::vector<Alone>& alone,
                               const BlockingParams& params) {
  return measurements::valuesOf(kMeasurements, PairView(c, j, i, segments, alone, params));
}

}  // namespace pair_check

const std::vector<std::string>& blockingFeatureNames() {
  static const std::vector<std::string> names = measurements::namesOf(pair_check::kMeasurements);
  return names;
}

}  // namespace pilepick
