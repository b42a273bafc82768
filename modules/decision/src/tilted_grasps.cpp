#include "tilted_grasps.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "jaw_checks.h"
#include "pilepick/decision/grasp_estimator.h"
#include "text.h"

namespace pilepick {
namespace {

bool collided(const GraspCandidate& c) {
  for (const char* kind : {"bin collision", "finger blocked", "palm blocked", "approach blocked"})
    if (c.rejection.rfind(kind, 0) == 0) return true;
  return false;
}

std::string deg(double rad) { return text::num("%.0f deg", rad * 180 / 3.14159265358979323846); }
std::string mm(double metres) { return text::num("%.1f mm", 1000 * metres); }

// What one leaned candidate is measured against: the segment's seen points and the hand.
struct Leaning {
  std::vector<Eigen::Vector3d> points, normals;  // finite seen points, their normals (zero: unknown)
  int index = 0;
  double support = 0;
  double reach = 0;  // how deep the fingertips go past the first point they meet
  const OccupancyQuery* occupancy = nullptr;
  const GripperModel* gripper = nullptr;
  const BinGeometry* bin = nullptr;
  const GraspParams* params = nullptr;
};

// The object between the leaned jaws, measured across their closing axis (hand frame).
struct Span {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  int between = 0;
  std::vector<std::size_t> seen_between;  // points whose seen surface is itself between the jaws
  std::vector<double> flank_x;            // where a column's unseen part meets the jaws' bounds
};

// The width across the leaned closing axis, of the object as solid below what is seen of it
// down to its support: seen from above, its flanks and what lies under an overhang are not
// seen, and a leaned finger reaches down beside them.
Span spanBetweenJaws(const Leaning& l, const Eigen::Isometry3d& local, double tip) {
  Span s;
  const double half_width = 0.5 * l.gripper->finger_width;
  for (std::size_t k = 0; k < l.points.size(); ++k) {
    const Eigen::Vector3d& p = l.points[k];
    const Eigen::Vector3d top = local * p;
    const Eigen::Vector3d down = local * Eigen::Vector3d(p.x(), p.y(), l.support) - top;
    double t0 = 0, t1 = 1;  // the part of the column inside the slab, above the tips
    auto keep = [&](double at0, double slope, double bound) {  // at0 + slope t <= bound
      if (std::abs(slope) < 1e-12) {
        if (at0 > bound) t1 = -1;
      } else if (slope > 0) {
        t1 = std::min(t1, (bound - at0) / slope);
      } else {
        t0 = std::max(t0, (bound - at0) / slope);
      }
    };
    keep(top.y(), down.y(), half_width);
    keep(-top.y(), -down.y(), half_width);
    keep(top.z(), down.z(), tip);
    if (t0 > t1) continue;
    for (const double t : {t0, t1}) {
      const double x = top.x() + t * down.x();
      s.lo = std::min(s.lo, x);
      s.hi = std::max(s.hi, x);
    }
    ++s.between;
    if (t0 == 0) s.seen_between.push_back(k);
    // A flank: an unseen side at least this long between the jaws, not the sliver the
    // fingertips' plane cuts off a top.
    constexpr double kFlankMin = 0.005;
    if ((t1 - t0) * down.norm() >= kFlankMin)
      for (const double t : {t0, t1})
        if (t > 0) s.flank_x.push_back(top.x() + t * down.x());
  }
  return s;
}

// The jaws hold where they press on faces turned towards them; where what is seen at a
// contact faces away (a box's top, taken across its corner) they slip, unless a flank below
// it takes the pad within the friction cone (a standing can's rim). Empty: both contacts hold.
std::string slipOf(const Leaning& l, const Eigen::Isometry3d& hand, const Span& span) {
  const GraspParams& params = *l.params;
  const Eigen::Isometry3d local = hand.inverse();
  const double min_contact_cos = std::cos(params.tilted_contact_cone);
  const bool flank_holds = std::abs(hand.linear()(2, 0)) <= std::sin(params.tilted_contact_cone);
  std::string slips;
  for (const int side : {-1, +1}) {
    const double extreme = side > 0 ? span.hi : span.lo;
    double facing = 0;
    int n = 0;
    for (const std::size_t k : span.seen_between) {
      const Eigen::Vector3d q = local * l.points[k];
      if (std::abs(q.x() - extreme) > params.tilted_contact_band) continue;
      facing += side * (hand.linear().col(0).dot(l.normals[k]));
      ++n;
    }
    const bool on_flank = flank_holds && std::any_of(span.flank_x.begin(), span.flank_x.end(), [&](double x) {
      return std::abs(x - extreme) <= params.tilted_contact_band;
    });
    if (n > 0 && facing / n < min_contact_cos && !on_flank)
      slips = std::string("the surface at the ") + (side > 0 ? "+" : "-") + "x finger faces " +
              deg(std::acos(std::clamp(facing / n, -1.0, 1.0))) + " away from the closing axis, " +
              deg(params.tilted_contact_cone) + " at most";
  }
  return slips;
}

// `base` leaned by `tilt` about its tool axis `about`, measured and checked: feasible with
// its score, or not with the reason.
GraspCandidate leaned(const Leaning& l, const GraspCandidate& base, double tilt, const Eigen::Vector3d& about) {
  const GripperModel& gripper = *l.gripper;
  const GraspParams& params = *l.params;
  GraspCandidate c = base;
  c.rejection.clear();
  c.colliders.clear();
  const Eigen::Isometry3d hand = base.pose * Eigen::AngleAxisd(tilt, about);
  const Eigen::Isometry3d local = hand.inverse();
  auto reject = [&](const std::string& why) {
    c.rejection = why + " (tilted " + deg(std::abs(tilt)) + ")";
    c.score = 0;
    c.feasible = false;
    return c;
  };
  // The first point the hand meets along the leaned approach: the fingertips go as deep
  // past it as a top-down grasp's, and the palm stays clear of it.
  const double palm_half = 0.5 * std::max(gripper.finger_width, gripper.palm_depth);
  double first = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : l.points) {
    const Eigen::Vector3d q = local * p;
    if (std::abs(q.y()) <= palm_half) first = std::min(first, q.z());
  }
  if (!std::isfinite(first)) return reject("too few points: none under the hand");
  const double tip = first + l.reach;
  const Span span = spanBetweenJaws(l, local, tip);
  c.pose = hand * Eigen::Translation3d(0.5 * (span.lo + span.hi), 0, tip);
  if (span.between < params.min_strip_points)
    return reject("too few points: " + std::to_string(span.between) + " between the jaws, " +
                  std::to_string(params.min_strip_points) + " needed to measure the width");
  c.depth = l.reach;
  c.width = span.hi - span.lo;
  c.opening = c.width + params.opening_margin;
  if (c.opening > gripper.max_opening && c.width + params.min_opening_margin <= gripper.max_opening)
    c.opening = gripper.max_opening;
  if (c.opening > gripper.max_opening)
    return reject("too wide for the gripper: needs a " + mm(c.opening) + " opening (width " + mm(c.width) + " + " +
                  mm(params.opening_margin) + " margin), max " + mm(gripper.max_opening));
  if (const std::string slips = slipOf(l, hand, span); !slips.empty()) return reject("would slip: " + slips);
  if (c.pose.translation().z() < l.support + params.floor_gap)
    return reject("too flat: between the fingertips the grasp would reach " +
                  mm(l.support + params.floor_gap - c.pose.translation().z()) + " below the object's support");
  c.width_margin = std::clamp((gripper.max_opening - c.opening) / gripper.max_opening, 0.0, 1.0);
  c.alignment = base.alignment * std::cos(tilt);
  if (const std::string collision = checkJaws(c, l.index, l.occupancy, gripper, *l.bin, params); !collision.empty())
    return reject(collision);
  c.score = graspScore(c, params);
  c.feasible = true;
  return c;
}

}  // namespace

std::vector<GraspCandidate> tiltedCandidates(const Segment& segment, int index,
                                             const std::vector<GraspCandidate>& top_down, double support,
                                             const OccupancyQuery* occupancy, const GripperModel& gripper,
                                             const BinGeometry& bin, const GraspParams& params) {
  Leaning l;
  const bool has_normals = segment.normals.size() == segment.points.size();
  for (std::size_t k = 0; k < segment.points.size(); ++k)
    if (segment.points[k].allFinite()) {
      l.points.push_back(segment.points[k].cast<double>());
      l.normals.push_back(has_normals && segment.normals[k].allFinite()
                              ? Eigen::Vector3d(segment.normals[k].cast<double>())
                              : Eigen::Vector3d::Zero());
    }
  l.index = index;
  l.support = support;
  l.reach = std::min(params.grasp_depth, gripper.finger_length - params.palm_gap);
  l.occupancy = occupancy;
  l.gripper = &gripper;
  l.bin = &bin;
  l.params = &params;
  std::vector<GraspCandidate> feasible, rejected;
  for (const GraspCandidate& base : top_down) {
    if (base.tool != Tool::Jaws || !collided(base)) continue;
    for (const double share : params.tilts)
      for (const int axis : {1, 0})
        for (const double sign : {1.0, -1.0}) {
          const double tilt = share * gripper.jaws_max_tilt;
          if (!(tilt > 0)) continue;
          const Eigen::Vector3d about = axis == 1 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
          GraspCandidate c = leaned(l, base, sign * tilt, about);
          if (c.feasible) feasible.push_back(std::move(c));
          else if (static_cast<int>(rejected.size()) < params.tilted_max) rejected.push_back(std::move(c));
        }
  }
  std::stable_sort(feasible.begin(), feasible.end(),
                   [](const GraspCandidate& x, const GraspCandidate& y) { return x.score > y.score; });
  if (static_cast<int>(feasible.size()) > params.tilted_max) feasible.resize(static_cast<std::size_t>(params.tilted_max));
  feasible.insert(feasible.end(), rejected.begin(), rejected.end());
  return feasible;
}

}  // namespace pilepick
