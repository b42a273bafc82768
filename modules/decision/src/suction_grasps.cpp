#include "suction_grasps.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <Eigen/Eigenvalues>

#include "pilepick/decision/grasp_estimator.h"
#include "text.h"

namespace pilepick {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

// world_T_tcp with z along `approach` and x as near world x as the approach allows.
Eigen::Isometry3d approachPose(const Eigen::Vector3d& at, const Eigen::Vector3d& approach) {
  const Eigen::Vector3d z = approach.normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(z) * z;
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY().dot(z) * z;
  x.normalize();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = z.cross(x);
  pose.linear().col(2) = z;
  pose.translation() = at;
  return pose;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

std::vector<GraspCandidate> suctionCandidates(const Segment& s, int index, const OccupancyQuery* occupancy,
                                              const GripperModel& gripper, const BinGeometry& bin,
                                              const GraspParams& params) {
  const SuctionCup& cup = gripper.suction;
  if (!cup.present()) return {};
  std::vector<Eigen::Vector3d> pts, facing;
  for (std::size_t k = 0; k < s.points.size(); ++k)
    if (s.points[k].allFinite()) {
      pts.push_back(s.points[k].cast<double>());
      facing.push_back(k < s.normals.size() && s.normals[k].allFinite() ? Eigen::Vector3d(s.normals[k].cast<double>())
                                                                         : Eigen::Vector3d(Eigen::Vector3d::UnitZ()));
    }
  const double r = 0.5 * cup.diameter;
  // The footprint in cells of half the cup's radius. One seed per cell, the first point met
  // in it: a cup's radius apart the patches overlap enough to miss no face. The same cells
  // give each seed the few points its patch and lip can reach instead of all of them.
  const double cell = std::max(0.5 * r, 1e-3);
  const auto cellOf = [&](double x, double y) {
    return std::pair{std::lround(std::floor(x / cell)), std::lround(std::floor(y / cell))};
  };
  std::map<std::pair<long, long>, std::vector<std::size_t>> grid;
  for (std::size_t k = 0; k < pts.size(); ++k) grid[cellOf(pts[k].x(), pts[k].y())].push_back(k);
  // Every point within `radius` of `p` on the footprint (and some more), in no particular
  // order: what sums over them sorts its share first.
  const auto within = [&](const Eigen::Vector3d& p, double radius) {
    radius += 1e-9;  // the cell bounds' own rounding keeps no point at the edge out
    const auto [x0, y0] = cellOf(p.x() - radius, p.y() - radius);
    const auto [x1, y1] = cellOf(p.x() + radius, p.y() + radius);
    std::vector<std::size_t> out;
    for (long cx = x0; cx <= x1; ++cx)
      for (long cy = y0; cy <= y1; ++cy)
        if (const auto it = grid.find({cx, cy}); it != grid.end()) out.insert(out.end(), it->second.begin(), it->second.end());
    return out;
  };
  // A point the lip can reach lies within hypot(r, reach / 2) of its centre.
  const double lip_reach = std::hypot(r, 0.5 * cup.reach) * (1 + 1e-9);

  const Eigen::Vector2d centroid = s.centroid.allFinite() ? Eigen::Vector2d(s.centroid.head<2>()) : Eigen::Vector2d::Zero();
  double half_length = r;
  for (const auto& p : pts) half_length = std::max(half_length, (p.head<2>() - centroid).norm());

  std::vector<GraspCandidate> feasible, rejected;
  for (const auto& [key, in_cell] : grid) {
    const std::size_t k = in_cell.front();
    GraspCandidate c;
    c.segment = index;
    c.tool = Tool::Suction;
    c.width = cup.diameter;
    std::vector<std::size_t> near;
    for (const std::size_t q : within(pts[k], r))
      if ((pts[q] - pts[k]).norm() <= r) near.push_back(q);
    if (static_cast<int>(near.size()) < params.suction_min_points) continue;  // an edge or a sliver: no patch
    std::sort(near.begin(), near.end());  // the sums below in the order of all points, whatever the grid
    Eigen::Vector3d mean = Eigen::Vector3d::Zero(), up = Eigen::Vector3d::Zero();
    for (std::size_t q : near) mean += pts[q], up += facing[q];
    mean /= static_cast<double>(near.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (std::size_t q : near) cov += (pts[q] - mean) * (pts[q] - mean).transpose();
    Eigen::Vector3d n = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0);
    if (n.dot(up) < 0) n = -n;  // out of the object, towards the camera
    const Eigen::Vector3d centre = pts[k] - (pts[k] - mean).dot(n) * n;
    c.pose = approachPose(centre, -n);
    auto reject = [&](const std::string& why) {
      c.rejection = why;
      rejected.push_back(c);
    };
    const double tilt = std::acos(std::clamp(n.z(), -1.0, 1.0));
    if (tilt > cup.max_tilt) {
      reject("too steep for suction: the face turns " + text::num("%.0f", tilt * 360 / kTwoPi) + " deg from up, max " +
             text::num("%.0f", cup.max_tilt * 360 / kTwoPi));
      continue;
    }
    // The seal as the true-shape check judges it, on sector medians since the seen points
    // are noisy: every sector of the lip within `flatness` of the first it touches, and the
    // whole cup over seen surface of this object.
    const Eigen::Isometry3d local = c.pose.inverse();
    std::vector<std::vector<double>> lip(static_cast<std::size_t>(cup.lip_sectors));
    std::vector<char> inner(static_cast<std::size_t>(cup.lip_sectors), 0);
    for (const std::size_t q : within(centre, lip_reach)) {
      if ((pts[q] - centre).norm() > lip_reach) continue;
      const Eigen::Vector3d p = local * pts[q];
      const double d = p.head<2>().norm();
      if (d > r || std::abs(p.z()) > 0.5 * cup.reach) continue;
      const double a = std::atan2(p.y(), p.x()) + 0.5 * kTwoPi;
      const std::size_t sector = std::min(static_cast<std::size_t>(a / kTwoPi * cup.lip_sectors), lip.size() - 1);
      if (d >= 0.8 * r) lip[sector].push_back(p.z());
      else if (d >= 0.3 * r) inner[sector] = 1;
    }
    int unseen = 0;
    double contact = 0, worst = -1e9;
    std::vector<double> medians;
    for (std::size_t j = 0; j < lip.size(); ++j) {
      if (lip[j].empty() || !inner[j]) {
        ++unseen;
        continue;
      }
      medians.push_back(median(lip[j]));
    }
    if (unseen > 0) {
      reject("no seal: " + std::to_string(unseen) + " of " + std::to_string(cup.lip_sectors) +
             " sectors of the cup are not over the object's seen surface");
      continue;
    }
    contact = *std::min_element(medians.begin(), medians.end());
    for (double m : medians) worst = std::max(worst, m - contact);
    if (worst > cup.flatness) {
      reject("no seal: the surface leaves the lip by " + text::num("%.1f mm", 1000 * worst) + ", " +
             text::num("%.1f mm", 1000 * cup.flatness) + " allowed (curved or an edge)");
      continue;
    }
    c.pose = c.pose * Eigen::Translation3d(0, 0, contact);
    const Eigen::Isometry3d hand = gripper.handPose(c.pose, Tool::Suction);
    std::vector<GripperModel::Part> parts = gripper.parts(c.pose, 0, Tool::Suction);
    parts.push_back({"approach column", gripper.approachBox(hand, 0)});
    std::string collision;
    for (const auto& part : parts) {
      const std::string wall = bin.collision(part.box);
      if (!wall.empty()) {
        collision = std::string("bin collision: the ") + part.name + " " + wall;
        break;
      }
      // Only the lip touches the object: the hand behind it must stay out of it too (a cup
      // reaching into a mug would put the palm through its wall).
      const int own = std::string(part.name) == "suction cup" ? index : -1;
      if (occupancy && occupancy->blocked(part.box, own)) {
        collision = std::string(part.name) + " blocked: it overlaps occupied or unknown space";
        for (const int o : occupancy->occupants(part.box, own))
          if (o != index) c.colliders.push_back(o);
        break;
      }
    }
    if (!collision.empty()) {
      std::sort(c.colliders.begin(), c.colliders.end());
      c.colliders.erase(std::unique(c.colliders.begin(), c.colliders.end()), c.colliders.end());
      reject(collision);
      continue;
    }
    OrientedBox room = gripper.cupBox(c.pose);
    const double grow = params.clearance_steps.empty() ? 0.0 : params.clearance_steps.front();
    room.size.x() += 2 * grow;
    room.size.y() += 2 * grow;
    c.width_margin = std::clamp(1 - worst / cup.flatness, 0.0, 1.0);
    c.alignment = cup.max_tilt > 0 ? std::clamp(1 - tilt / cup.max_tilt, 0.0, 1.0) : 1.0;
    c.clearance = !occupancy || !occupancy->blocked(room, index) ? 1.0 : 0.0;
    c.centrality = 1 - std::clamp((c.pose.translation().head<2>() - centroid).norm() / half_length, 0.0, 1.0);
    c.score = graspScore(c, params);
    c.feasible = true;
    feasible.push_back(c);
  }
  std::stable_sort(feasible.begin(), feasible.end(), [](const GraspCandidate& a, const GraspCandidate& b) { return a.score > b.score; });
  std::vector<GraspCandidate> out;
  for (const GraspCandidate& c : feasible) {
    if (static_cast<int>(out.size()) >= params.suction_max) break;
    const bool apart = std::all_of(out.begin(), out.end(), [&](const GraspCandidate& o) {
      return (o.pose.translation() - c.pose.translation()).norm() >= r;
    });
    if (apart) out.push_back(c);
  }
  // A few of the rejected, those nearest the middle, say why the rest failed; all of them
  // would drown the jaws' reasons.
  const auto off = [&](const GraspCandidate& c) { return (c.pose.translation().head<2>() - centroid).norm(); };
  std::stable_sort(rejected.begin(), rejected.end(), [&](const GraspCandidate& a, const GraspCandidate& b) { return off(a) < off(b); });
  for (std::size_t k = 0; k < rejected.size() && k < static_cast<std::size_t>(params.suction_max); ++k) out.push_back(rejected[k]);
  return out;
}

}  // namespace pilepick
