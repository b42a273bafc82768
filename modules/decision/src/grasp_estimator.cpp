#include "pilepick/decision/grasp_estimator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <Eigen/Eigenvalues>

#include "footprint.h"
#include "jaw_checks.h"
#include "suction_grasps.h"
#include "text.h"
#include "tilted_grasps.h"

namespace pilepick {
namespace {

std::string mm(double metres) { return text::num("%.1f mm", 1000 * metres); }

// world_T_tcp for a top-down grasp: z down, x along the closing axis `a` (horizontal).
Eigen::Isometry3d topDownPose(const Eigen::Vector2d& center, double z, const Eigen::Vector2d& a) {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(a.x(), a.y(), 0);
  r.col(2) = -Eigen::Vector3d::UnitZ();
  r.col(1) = r.col(2).cross(r.col(0));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = Eigen::Vector3d(center.x(), center.y(), z);
  return pose;
}

}  // namespace

GraspEstimator::GraspEstimator(const GripperModel& gripper, const BinGeometry& bin, const GraspParams& params)
    : gripper_(gripper), bin_(bin), params_(params) {}

std::vector<GraspCandidate> GraspEstimator::estimate(const Segment& s, int index, const OccupancyQuery* occupancy) const {
  std::vector<GraspCandidate> out;
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : s.points)
    if (p.allFinite()) pts.push_back(p.cast<double>());
  if (static_cast<int>(pts.size()) < params_.min_points) {
    GraspCandidate c;
    c.segment = index;
    c.pose.translation() = s.centroid;
    c.rejection = "too few points: " + std::to_string(pts.size()) + " visible points, " +
                  std::to_string(params_.min_points) + " needed to estimate a grasp";
    out.push_back(c);
    return out;
  }

  // The footprint's principal axes: the jaws close across the narrow one.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : pts) mean += p.head<2>();
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : pts) cov += (p.head<2>() - mean) * (p.head<2>() - mean).transpose();
  cov /= static_cast<double>(pts.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d narrow = eig.eigenvectors().col(0).normalized();
  const Eigen::Vector2d along = eig.eigenvectors().col(1).normalized();
  const double l0 = std::max(0.0, eig.eigenvalues()(0)), l1 = std::max(0.0, eig.eigenvalues()(1));
  // 0 for a round footprint (every direction as good), towards 1 for a long one.
  const double elongation = l1 > 1e-16 ? 1 - std::sqrt(l0 / l1) : 0.0;

  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::size_t highest = 0;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const double t = (pts[k].head<2>() - mean).dot(along);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
    if (pts[k].z() > pts[highest].z()) highest = k;
  }
  const double length = hi - lo;
  std::vector<Eigen::Vector2d> positions{mean};
  if (length > 2 * gripper_.finger_width) {
    const Eigen::Vector2d mid = mean + along * (0.5 * (lo + hi));
    positions.push_back(mid + along * (0.25 * length));
    positions.push_back(mid - along * (0.25 * length));
  }
  double mean_z = 0;
  for (const auto& p : pts) mean_z += p.z();
  mean_z /= static_cast<double>(pts.size());
  const Eigen::Vector2d top_xy = pts[highest].head<2>();
  if (pts[highest].z() - mean_z >= params_.top_rise &&
      std::all_of(positions.begin(), positions.end(), [&](const Eigen::Vector2d& q) { return (q - top_xy).norm() > 0.01; }))
    positions.push_back(top_xy);

  // What the object rests on: the bottom of its full box, never below the bin floor. A box
  // too thin to pinch says nothing of the support (fusion without a support height puts its
  // bottom at the lowest visible point), nor does a missing one: then the floor, and the
  // occupancy check keeps the fingers out of whatever lies below.
  const double floor = bin_.toWorld(Eigen::Vector3d::Zero()).z();
  double support = floor;
  if (footprint::valid(s.full_box) && s.full_box.size.z() >= params_.min_depth + params_.floor_gap) {
    support = footprint::bottom(s.full_box);
    for (const auto& p : pts) support = std::min(support, p.z());
    support = std::max(support, floor);
  }
  const Eigen::Vector2d centroid = s.centroid.allFinite() ? Eigen::Vector2d(s.centroid.head<2>()) : mean;
  const double half_length = std::max(0.5 * length, gripper_.finger_width);
  const bool use_full = s.hidden_fraction > params_.hidden_width_fraction && footprint::valid(s.full_box);
  const footprint::Polygon full = use_full ? footprint::ofBox(s.full_box) : footprint::Polygon{};

  for (const Eigen::Vector2d& pos : positions) {
    for (const double angle : params_.angles) {
      const Eigen::Vector2d a = Eigen::Rotation2Dd(angle) * narrow;
      const Eigen::Vector2d b(-a.y(), a.x());
      GraspCandidate c;
      c.segment = index;
      c.angle = angle;
      c.alignment = 1 - elongation * (1 - std::abs(std::cos(angle)));
      auto reject = [&](const std::string& why) {
        c.rejection = why;
        c.score = 0;
        out.push_back(c);
      };

      // The strip the fingers span, across the closing axis.
      std::vector<const Eigen::Vector3d*> strip;
      double local_top = -std::numeric_limits<double>::infinity();
      for (const auto& p : pts)
        if (std::abs((p.head<2>() - pos).dot(b)) <= 0.5 * gripper_.finger_width) {
          strip.push_back(&p);
          local_top = std::max(local_top, p.z());
        }
      c.pose = topDownPose(pos, strip.empty() ? s.top.z() : local_top, a);
      if (static_cast<int>(strip.size()) < params_.min_strip_points) {
        reject("too few points: " + std::to_string(strip.size()) + " between the jaws, " +
               std::to_string(params_.min_strip_points) + " needed to measure the width");
        continue;
      }
      // Deep enough to hold, shallow enough that the palm clears the top and the
      // fingertips clear whatever the object rests on.
      const double room = local_top - support - params_.floor_gap;
      c.depth = std::min({params_.grasp_depth, gripper_.finger_length - params_.palm_gap, room});
      if (c.depth < params_.min_depth) {
        reject("too flat: its top is " + mm(local_top - support) + " above its support, " +
               mm(params_.min_depth + params_.floor_gap) + " needed to pinch it");
        continue;
      }
      const double tcp_z = local_top - c.depth;
      // The parts the jaws could close on: the points between the jaws above the fingertips,
      // split where a finger fits between them. A box is one part; a bowl, mug or cup seen
      // from above is two walls with its cavity between them, each a grasp of its own.
      std::vector<double> ts;
      for (const auto* p : strip)
        if (p->z() >= tcp_z) ts.push_back((p->head<2>() - pos).dot(a));
      std::sort(ts.begin(), ts.end());
      std::vector<Eigen::Vector2d> parts_t;
      const double finger_gap = gripper_.finger_thickness + params_.opening_margin;
      for (std::size_t k = 0; k < ts.size(); ++k) {
        if (k == 0 || ts[k] - ts[k - 1] > finger_gap) parts_t.push_back({ts[k], ts[k]});
        else parts_t.back().y() = ts[k];
      }
      if (use_full || parts_t.size() < 2) parts_t.assign(1, {ts.empty() ? 0.0 : ts.front(), ts.empty() ? 0.0 : ts.back()});
      const GraspCandidate base = c;
      for (std::size_t part = 0; part < parts_t.size(); ++part) {
        c = base;
        double w_lo = parts_t[part].x(), w_hi = parts_t[part].y();
        if (use_full) {  // a partly hidden object may be wider than what is seen of it
          const footprint::Polygon band = footprint::rectangle(pos, a, 10.0, gripper_.finger_width);
          const footprint::Polygon cut = footprint::intersect(full, band);
          if (!cut.empty()) {
            const Eigen::Vector2d e = footprint::extent(cut, pos, a);
            w_lo = std::min(w_lo, e.x());
            w_hi = std::max(w_hi, e.y());
          }
        }
        c.width = w_hi - w_lo;
        c.opening = c.width + params_.opening_margin;
        const Eigen::Vector2d center = pos + a * (0.5 * (w_lo + w_hi));
        c.pose = topDownPose(center, tcp_z, a);
        c.width_margin = std::clamp((gripper_.max_opening - c.opening) / gripper_.max_opening, 0.0, 1.0);
        c.centrality = 1 - std::clamp((center - centroid).norm() / half_length, 0.0, 1.0);
        // A wide object gets what slack the jaws have left, down to the least margin.
        if (c.opening > gripper_.max_opening && c.width + params_.min_opening_margin <= gripper_.max_opening)
          c.opening = gripper_.max_opening;
        if (c.opening > gripper_.max_opening) {
          reject("too wide for the gripper: needs a " + mm(c.opening) + " opening (width " + mm(c.width) + " + " +
                 mm(params_.opening_margin) + " margin), max " + mm(gripper_.max_opening));
          continue;
        }

        const std::string collision = checkJaws(c, index, occupancy, gripper_, bin_, params_);
        if (!collision.empty()) {
          reject(collision);
          continue;
        }
        c.score = graspScore(c, params_);
        c.feasible = true;
        out.push_back(c);
      }
    }
  }
  const bool jaws_free = std::any_of(out.begin(), out.end(), [](const GraspCandidate& c) { return c.feasible; });
  if (!jaws_free && !use_full)
    for (GraspCandidate& c : tiltedCandidates(s, index, out, support, occupancy, gripper_, bin_, params_)) out.push_back(std::move(c));
  for (GraspCandidate& c : suctionCandidates(s, index, occupancy, gripper_, bin_, params_)) out.push_back(std::move(c));
  std::stable_sort(out.begin(), out.end(), [](const GraspCandidate& x, const GraspCandidate& y) {
    if (x.feasible != y.feasible) return x.feasible;
    if (!x.feasible) return false;
    if (x.tool != y.tool) return x.tool == Tool::Jaws;
    return x.score > y.score;
  });
  return out;
}

double graspScore(const GraspCandidate& c, const GraspParams& p) {
  const double wsum = p.w_width + p.w_alignment + p.w_clearance + p.w_centrality;
  if (!(wsum > 0)) return 0.0;
  return (p.w_width * c.width_margin + p.w_alignment * c.alignment + p.w_clearance * c.clearance +
          p.w_centrality * c.centrality) /
         wsum;
}

const GraspCandidate* bestGrasp(const std::vector<GraspCandidate>& candidates) {
  for (const auto& c : candidates)
    if (c.feasible) return &c;
  return nullptr;
}

double leanFromDown(const GraspCandidate& c) { return std::acos(std::clamp(-c.pose.linear()(2, 2), -1.0, 1.0)); }

std::string rejectionSummary(const std::vector<GraspCandidate>& candidates) {
  std::map<std::string, int> kinds;
  const GraspCandidate* first = nullptr;
  int rejected = 0;
  for (const auto& c : candidates) {
    if (c.feasible) continue;
    ++rejected;
    if (!first) first = &c;
    kinds[c.rejection.substr(0, c.rejection.find(':'))]++;
  }
  if (!first) return candidates.empty() ? "no candidates" : "a candidate is feasible";
  std::string s = std::to_string(rejected) + (rejected == 1 ? " candidate" : " candidates") + " rejected: ";
  bool comma = false;
  for (const auto& [kind, n] : kinds) {
    s += (comma ? ", " : "") + kind + " (" + std::to_string(n) + ")";
    comma = true;
  }
  return s + "; first: " + first->rejection;
}

}  // namespace pilepick
