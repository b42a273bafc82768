#include "pilepick/decision/sweep_estimator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "footprint.h"
#include "text.h"
#include "pilepick/decision/blocking.h"

namespace pilepick {
namespace {

std::string xy(const Eigen::Vector3d& p) { return "(" + text::num("%.3f", p.x()) + ", " + text::num("%.3f", p.y()) + ")"; }

// Whether a line from `start` heading `direction` repeats `before`: a start within 2 cm,
// about the same heading.
bool repeats(const Eigen::Vector3d& start, const Eigen::Vector3d& direction, const SweepAction& before) {
  return (before.start - start).head<2>().norm() < 0.02 && before.direction.dot(direction) > 0.9;
}

// A hiding place with what the line needs: the target's height there and the footprint.
struct Place {
  HidingPlace place;
  double target_height = 0;
  footprint::Polygon area;
};

std::vector<Place> findPlaces(const Eigen::Vector3d& dims, const Segments& segments, const BinGeometry& bin,
                              const SweepParams& params) {
  const std::vector<RestingPose> poses = restingPoses(dims);
  std::vector<Place> fits, all;
  for (int i = 0; i < static_cast<int>(segments.size()); ++i) {
    const Segment& s = segments[i];
    const OrientedBox& box = footprint::valid(s.full_box) ? s.full_box : s.box;
    Place p;
    p.area = footprint::ofBox(box);
    const double area = footprint::area(p.area);
    const Eigen::Vector2d sides = footprint::rectangleSides(p.area);
    // Room under the segment: from the floor to its top, less its own thickness.
    const double top = bin.toBin(Eigen::Vector3d(box.center.x(), box.center.y(), topHeight(s))).z();
    const double room = top - params.min_thickness;
    if (area <= 0 || room <= 0) continue;
    p.place.segment = i;
    p.place.volume = area * room;
    p.place.center = box.center;
    const std::string what = text::segment(segments, i) +
                             ": footprint " + text::num("%.3f", sides.x()) + " x " + text::num("%.3f", sides.y()) + " m, top " +
                             text::num("%.3f", top) + " m";
    // The lowest pose that fits decides: the lower the target lies, the easier it hides.
    const RestingPose* fit = nullptr;
    for (const auto& pose : poses)
      if (sides.x() >= params.cover_fraction * pose.long_side && sides.y() >= params.cover_fraction * pose.short_side &&
          room >= pose.height) {
        fit = &pose;
        break;
      }
    if (fit) {
      p.target_height = fit->height;
      p.place.evidence = what + ": could hide the target lying " + text::num("%.3f", fit->long_side) + " x " +
                         text::num("%.3f", fit->short_side) + " m, " + text::num("%.3f", fit->height) + " m high; hidden volume " +
                         text::num("%.2e", p.place.volume) + " m^3";
      fits.push_back(p);
    } else {
      p.target_height = poses.front().height;
      p.place.evidence = what + ": too small or low to hide the target alone (with neighbours: hidden volume " +
                         text::num("%.2e", p.place.volume) + " m^3)";
      all.push_back(p);
    }
  }
  // When no one segment can hide it, it may lie under several: weigh them all.
  std::vector<Place> places = fits.empty() ? all : fits;
  double total = 0;
  for (const auto& p : places) total += p.place.volume;
  for (auto& p : places) p.place.probability = total > 0 ? p.place.volume / total : 0.0;
  std::stable_sort(places.begin(), places.end(),
                   [](const Place& a, const Place& b) { return a.place.probability > b.place.probability; });
  return places;
}

// The line through the first place, of the four along the bin's axes: for a push it goes
// push_length past the place's centre and prefers heading away from the walls.
void chooseLine(SweepEstimate& est, const std::vector<Place>& places, double height, bool push,
                const OccupancyQuery* occupancy, const std::vector<SweepAction>& futile, const GripperModel& gripper,
                const BinGeometry& bin, const SweepParams& params) {
  const Eigen::Vector2d half(0.5 * bin.inner_size.x() - est.margin, 0.5 * bin.inner_size.y() - est.margin);
  if (half.minCoeff() < 0) {
    est.evidence.push_back("the bin is too small to sweep " + text::num("%.3f", est.margin) + " m from its walls");
    return;
  }
  // Aim at the most probable place, kept inside the safe rectangle.
  const Place& aim = places.front();
  const Eigen::Vector3d aim_bin = bin.toBin(aim.place.center);
  const Eigen::Vector2d focus = aim_bin.head<2>().cwiseMax(-half).cwiseMin(half);
  est.focus = bin.toWorld(Eigen::Vector3d(focus.x(), focus.y(), height));

  // Footprints in the bin frame, for the line's start and the crossed probability.
  std::vector<footprint::Polygon> areas;
  for (const auto& p : places) {
    footprint::Polygon local;
    for (const auto& v : p.area) local.push_back(bin.toBin(Eigen::Vector3d(v.x(), v.y(), aim.place.center.z())).head<2>());
    areas.push_back(local);
  }

  struct Line {
    Eigen::Vector2d start, end, dir;
    double length = 0, crossed = 0;
    double inward = 0;        // a push's heading toward the bin's centre, -1..1
    bool fresh = true;        // not a repeat of a sweep that moved nothing
    bool start_free = true;   // no occupied or unknown space where the tool comes down
    bool start_beside = true; // the start keeps the approach gap before the covering segment
  };
  std::vector<Line> lines;
  const char* names[] = {"+x", "-x", "+y", "-y"};
  const Eigen::Vector2d dirs[] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (int k = 0; k < 4; ++k) {
    Line l;
    l.dir = dirs[k];
    // Start just before the covering segment so the tool comes down beside it, not on it.
    const Eigen::Vector2d back = footprint::extent(areas.front(), focus, l.dir);
    l.start = (focus + l.dir * (std::min(back.x(), 0.0) - params.approach_gap)).cwiseMax(-half).cwiseMin(half);
    const double far = half.dot(l.dir.cwiseAbs());  // the safe boundary ahead, along the direction
    // Far enough to move the cover off the place (or a pushed object by push_length), no
    // farther: a longer line crowds the pile against the far wall.
    const double reach = push ? params.push_length : back.y() + params.sweep_past;
    l.end = focus + l.dir * std::min(far - focus.dot(l.dir), std::max(reach, 0.0));
    if (push && focus.norm() > 1e-6) l.inward = -l.dir.dot(focus.normalized());
    l.length = (l.end - l.start).dot(l.dir);
    if (l.length <= 1e-6) continue;
    // Near a wall the start is pulled in, possibly onto the covering segment.
    l.start_beside = footprint::extent(areas.front(), l.start, l.dir).x() >= params.approach_gap - 1e-6;
    for (std::size_t p = 0; p < places.size(); ++p) {
      bool hit = false;
      for (double t = 0; t <= l.length && !hit; t += 0.005) hit = footprint::contains(areas[p], l.start + l.dir * t);
      if (hit) l.crossed += places[p].place.probability;
    }
    if (occupancy) {
      // The closed gripper, broad side first, lowered to the sweep height at the start.
      OrientedBox tool;
      const double tall = gripper.finger_length + gripper.palm_height;
      tool.center = bin.toWorld(Eigen::Vector3d(l.start.x(), l.start.y(), height + 0.5 * tall));
      tool.size = Eigen::Vector3d(gripper.palm_depth, gripper.palm_width, tall);
      tool.rotation = Eigen::Quaterniond(bin.pose.linear()) *
                      Eigen::Quaterniond(Eigen::AngleAxisd(std::atan2(l.dir.y(), l.dir.x()), Eigen::Vector3d::UnitZ()));
      l.start_free = !occupancy->blocked(tool, -1);
    }
    const Eigen::Vector3d start_world = bin.toWorld(Eigen::Vector3d(l.start.x(), l.start.y(), height));
    const Eigen::Vector3d dir_world = bin.pose.linear() * Eigen::Vector3d(l.dir.x(), l.dir.y(), 0);
    for (const SweepAction& f : futile)
      if (repeats(start_world, dir_world, f)) l.fresh = false;
    est.evidence.push_back(std::string("sweep ") + names[k] + ": " + text::num("%.3f", l.length) + " m, crosses p=" +
                           text::num("%.2f", l.crossed) + (l.start_beside ? "" : ", starts on the covering segment") +
                           (l.start_free ? "" : ", start occupied") + (l.fresh ? "" : ", moved nothing before"));
    lines.push_back(l);
  }
  if (lines.empty()) {
    est.evidence.push_back("no room for a sweep line inside the wall margin");
    return;
  }
  const auto best = std::max_element(lines.begin(), lines.end(), [&](const Line& a, const Line& b) {
    auto key = [&](const Line& l) {
      return std::make_tuple(l.fresh, l.start_free, l.start_beside, l.length >= params.min_length, l.inward > 0.5,
                             l.crossed, l.length);
    };
    return key(a) < key(b);  // ties keep the first direction: +x, -x, +y, -y
  });
  est.found = true;
  est.sweep.height = height;
  est.sweep.start = bin.toWorld(Eigen::Vector3d(best->start.x(), best->start.y(), height));
  est.sweep.end = bin.toWorld(Eigen::Vector3d(best->end.x(), best->end.y(), height));
  est.sweep.direction = (est.sweep.end - est.sweep.start).normalized();
  est.evidence.push_back("sweep from " + xy(est.sweep.start) + " to " + xy(est.sweep.end) + " at " + text::num("%.3f", height) +
                         " m through segment " + std::to_string(aim.place.segment) + ", " + text::num("%.3f", est.margin) +
                         " m from the walls" + (best->start_free ? "" : " (its start may be occupied)"));
}


}  // namespace

std::vector<RestingPose> restingPoses(const Eigen::Vector3d& dimensions) {
  if (!dimensions.allFinite() || dimensions.minCoeff() <= 0)
    throw std::invalid_argument("target dimensions must be three positive lengths");
  std::array<double, 3> d{dimensions.x(), dimensions.y(), dimensions.z()};
  std::sort(d.begin(), d.end());
  return {{d[2], d[1], d[0]}, {d[2], d[0], d[1]}, {d[1], d[0], d[2]}};
}

SweepEstimator::SweepEstimator(const GripperModel& gripper, const BinGeometry& bin, const SweepParams& params)
    : gripper_(gripper), bin_(bin), params_(params) {}

double SweepEstimator::wallMargin() const {
  return params_.wall_margin + 0.5 * std::max({gripper_.palm_width, gripper_.palm_depth, gripper_.finger_width});
}

std::vector<HidingPlace> SweepEstimator::hidingPlaces(const Eigen::Vector3d& target_dimensions,
                                                      const Segments& segments) const {
  std::vector<HidingPlace> out;
  for (auto& p : findPlaces(target_dimensions, segments, bin_, params_)) out.push_back(p.place);
  return out;
}

SweepEstimate SweepEstimator::estimate(const Eigen::Vector3d& target_dimensions, const Segments& segments,
                                       const OccupancyQuery* occupancy, const std::vector<SweepAction>& futile) const {
  SweepEstimate est;
  est.margin = wallMargin();
  const std::vector<Place> places = findPlaces(target_dimensions, segments, bin_, params_);
  for (const auto& p : places) {
    est.places.push_back(p.place);
    est.evidence.push_back("hiding place p=" + text::num("%.2f", p.place.probability) + ": " + p.place.evidence);
  }
  if (places.empty()) {
    est.evidence.push_back("nothing in the bin is high enough to hide the target: no sweep");
    return est;
  }
  const Place& aim = places.front();
  const double height = std::clamp(aim.target_height + params_.height_above_target, params_.min_height,
                                   bin_.wall_height);
  chooseLine(est, places, height, false, occupancy, futile, gripper_, bin_, params_);
  return est;
}

SweepEstimate SweepEstimator::push(int segment, const Segments& segments, const OccupancyQuery* occupancy,
                                   const std::vector<SweepAction>& futile) const {
  if (segment < 0 || segment >= static_cast<int>(segments.size()))
    throw std::invalid_argument("push: segment " + std::to_string(segment) + " of " + std::to_string(segments.size()));
  SweepEstimate est;
  est.margin = wallMargin();
  const Segment& s = segments[static_cast<std::size_t>(segment)];
  const OrientedBox& box = footprint::valid(s.full_box) ? s.full_box : s.box;
  Place p;
  p.area = footprint::ofBox(box);
  p.place.segment = segment;
  p.place.probability = 1;
  p.place.center = box.center;
  p.place.evidence = text::segment(segments, segment) + ": pushed";
  // The fingertips at half its height: low enough to move it, not to ride over it.
  const double top = bin_.toBin(Eigen::Vector3d(box.center.x(), box.center.y(), topHeight(s))).z();
  const double height = std::clamp(0.5 * top, params_.min_height, std::max(params_.min_height, bin_.wall_height));
  chooseLine(est, {p}, height, true, occupancy, futile, gripper_, bin_, params_);
  if (est.found) est.evidence.push_back("push " + text::segment(segments, segment) + " at " + text::num("%.3f", height) + " m");
  return est;
}

SweepEstimate SweepEstimator::drag(int segment, const Segments& segments, const std::vector<SweepAction>& futile) const {
  if (segment < 0 || segment >= static_cast<int>(segments.size()))
    throw std::invalid_argument("drag: segment " + std::to_string(segment) + " of " + std::to_string(segments.size()));
  SweepEstimate est;
  const Segment& s = segments[static_cast<std::size_t>(segment)];
  const OrientedBox& box = footprint::valid(s.full_box) ? s.full_box : s.box;
  const std::string name = text::segment(segments, segment);
  // How close its footprint comes to each wall, and the way off the close ones.
  const Eigen::Vector2d half = 0.5 * bin_.inner_size;
  Eigen::Vector2d lo = half, hi = -half;
  for (const Eigen::Vector2d& v : footprint::ofBox(box)) {
    const Eigen::Vector2d p = bin_.toBin(Eigen::Vector3d(v.x(), v.y(), box.center.z())).head<2>();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // The walls within the gap, closest first, each with the way off it.
  std::vector<std::tuple<double, Eigen::Vector2d, std::string>> close;
  const auto wall = [&](double gap, const Eigen::Vector2d& inward, const char* which) {
    if (gap <= params_.drag_wall_gap)
      close.emplace_back(gap, inward, std::string(which) + " wall " + text::num("%.3f", std::max(gap, 0.0)) + " m away");
  };
  wall(lo.x() + half.x(), {1, 0}, "-x");
  wall(half.x() - hi.x(), {-1, 0}, "+x");
  wall(lo.y() + half.y(), {0, 1}, "-y");
  wall(half.y() - hi.y(), {0, -1}, "+y");
  if (close.empty()) {
    est.evidence.push_back("no drag of " + name + ": no wall within " + text::num("%.3f", params_.drag_wall_gap) + " m");
    return est;
  }
  std::stable_sort(close.begin(), close.end(), [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
  std::string walls;
  for (const auto& c : close) walls += (walls.empty() ? "" : " and ") + std::get<2>(c);
  // Off every close wall at once (out of a corner diagonally), else off the closest wall alone.
  std::vector<Eigen::Vector2d> ways;
  if (close.size() > 1) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const auto& c : close) sum += std::get<1>(c);
    if (sum.norm() > 1e-9) ways.push_back(sum.normalized());
  }
  for (const auto& c : close) ways.push_back(std::get<1>(c));
  const Eigen::Vector3d top_bin = bin_.toBin(Eigen::Vector3d(box.center.x(), box.center.y(), topHeight(s)));
  const Eigen::Vector2d top = top_bin.head<2>();
  // The closed gripper, jaws along the line, kept 3 mm inside the walls.
  constexpr double kWallClearance = 0.003;
  bool found = false;
  Eigen::Vector2d start, end, dir;
  std::string why;
  for (const Eigen::Vector2d& way : ways) {
    const Eigen::Vector2d reach(0.5 * (gripper_.palm_depth * std::abs(way.x()) + gripper_.palm_width * std::abs(way.y())),
                                0.5 * (gripper_.palm_depth * std::abs(way.y()) + gripper_.palm_width * std::abs(way.x())));
    const Eigen::Vector2d room = half - reach - Eigen::Vector2d::Constant(kWallClearance);
    if (room.minCoeff() <= 0) {
      why = "the bin is too small for the closed gripper";
      continue;
    }
    start = (top - way * params_.drag_over).cwiseMax(-room).cwiseMin(room);
    end = (start + way * params_.drag_length).cwiseMax(-room).cwiseMin(room);
    // The fingertips must come down on the top, not beside it.
    const Eigen::Vector2d off = top - start;
    const Eigen::Vector2d across(-way.y(), way.x());
    if (std::abs(off.dot(way)) > 0.5 * gripper_.finger_width + params_.drag_over ||
        std::abs(off.dot(across)) > gripper_.finger_thickness + params_.drag_over) {
      why = "the closed gripper cannot reach its top without meeting a wall";
      continue;
    }
    if ((end - start).norm() < 0.5 * params_.drag_length) {
      why = "no room to drag it";
      continue;
    }
    dir = way;
    found = true;
    break;
  }
  if (!found) {
    est.evidence.push_back("no drag of " + name + " (" + walls + "): " + why);
    return est;
  }
  const double height = std::max(top_bin.z() - params_.drag_press, params_.min_height);
  SweepAction& d = est.sweep;
  d.drag = true;
  d.height = height;
  d.start = bin_.toWorld(Eigen::Vector3d(start.x(), start.y(), height));
  d.end = bin_.toWorld(Eigen::Vector3d(end.x(), end.y(), height));
  d.direction = bin_.pose.linear() * Eigen::Vector3d(dir.x(), dir.y(), 0);
  for (const SweepAction& f : futile)
    if (f.drag && repeats(d.start, d.direction, f)) {
      est.evidence.push_back("no drag of " + name + ": the same drag moved nothing before");
      return est;
    }
  est.focus = bin_.toWorld(top_bin);
  est.margin = kWallClearance;
  est.found = true;
  est.evidence.push_back("drag " + name + " (" + walls + ") from " + xy(d.start) + " to " + xy(d.end) + ", fingertips pressing its top at " +
                         text::num("%.3f", top_bin.z()) + " m");
  return est;
}

}  // namespace pilepick
