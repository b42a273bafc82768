#include "suction_grasps.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <utility>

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

// Reorders `v`.
double median(std::vector<double>& v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Points binned by their (x, y) into square cells, each cell's points in ascending order.
// The occupied cells only, sorted by x then y: a far outlier costs no memory.
class FootprintGrid {
public:
  FootprintGrid(const std::vector<Eigen::Vector3d>& pts, double cell) : cell_(cell) {
    std::vector<std::tuple<long, long, std::size_t>> keyed(pts.size());
    for (std::size_t k = 0; k < pts.size(); ++k) keyed[k] = {cellOf(pts[k].x()), cellOf(pts[k].y()), k};
    std::sort(keyed.begin(), keyed.end());
    for (std::size_t i = 0; i < keyed.size(); ++i) {
      const auto& [x, y, k] = keyed[i];
      if (cells_.empty() || cells_.back().x != x || cells_.back().y != y) cells_.push_back({x, y, i, i});
      ++cells_.back().end;
      points_.push_back(k);
    }
  }
  /// The first point of every occupied cell, cells by x then y.
  std::vector<std::size_t> seeds() const {
    std::vector<std::size_t> out;
    for (const Cell& c : cells_) out.push_back(points_[c.begin]);
    return out;
  }
  /// Calls `f` with every point within `radius` of `p` on the footprint, and some more.
  template <typename F>
  void forEachNear(const Eigen::Vector3d& p, double radius, F&& f) const {
    radius += 1e-9;  // the cell bounds' own rounding keeps no point at the edge out
    const long xa = cellOf(p.x() - radius), xb = cellOf(p.x() + radius);
    const long ya = cellOf(p.y() - radius), yb = cellOf(p.y() + radius);
    for (long x = xa; x <= xb; ++x) {
      auto c = std::lower_bound(cells_.begin(), cells_.end(), std::pair{x, ya},
                                [](const Cell& a, const std::pair<long, long>& b) { return std::pair{a.x, a.y} < b; });
      for (; c != cells_.end() && c->x == x && c->y <= yb; ++c)
        for (std::size_t i = c->begin; i < c->end; ++i) f(points_[i]);
    }
  }

private:
  struct Cell {
    long x, y;
    std::size_t begin, end;  // its points in points_
  };
  long cellOf(double v) const { return std::lround(std::floor(v / cell_)); }
  double cell_;
  std::vector<Cell> cells_;
  std::vector<std::size_t> points_;  // point indices, cell by cell
};

// A candidate turned down, and what says why: the words are written only for the few that
// are reported (a blocked one's are its own).
struct Rejected {
  enum Kind { Steep, Unsealed, Uneven, Blocked };
  GraspCandidate candidate;
  Kind kind;
  double value;  // the tilt (rad), the sectors off the surface, or how far the surface leaves the lip (m)

  std::string why(const SuctionCup& cup) const {
    switch (kind) {
      case Steep:
        return "too steep for suction: the face turns " + text::num("%.0f", value * 360 / kTwoPi) + " deg from up, max " +
               text::num("%.0f", cup.max_tilt * 360 / kTwoPi);
      case Unsealed:
        return "no seal: " + std::to_string(static_cast<int>(value)) + " of " + std::to_string(cup.lip_sectors) +
               " sectors of the cup are not over the object's seen surface";
      case Uneven:
        return "no seal: the surface leaves the lip by " + text::num("%.1f mm", 1000 * value) + ", " +
               text::num("%.1f mm", 1000 * cup.flatness) + " allowed (curved or an edge)";
      case Blocked: break;
    }
    return candidate.rejection;
  }
};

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
  if (pts.empty()) return {};
  const double r = 0.5 * cup.diameter;
  // The footprint in cells of half the cup's radius. One seed per cell, the first point met
  // in it: a cup's radius apart the patches overlap enough to miss no face. The same cells
  // give each seed the few points its patch and lip can reach instead of all of them.
  const FootprintGrid grid(pts, std::max(0.5 * r, 1e-3));
  // A point the lip can reach lies within hypot(r, reach / 2) of its centre.
  const double lip_reach = std::hypot(r, 0.5 * cup.reach) * (1 + 1e-9), lip_reach2 = lip_reach * lip_reach;

  const Eigen::Vector2d centroid = s.centroid.allFinite() ? Eigen::Vector2d(s.centroid.head<2>()) : Eigen::Vector2d::Zero();
  double half_length = r;
  for (const auto& p : pts) half_length = std::max(half_length, (p.head<2>() - centroid).norm());

  std::vector<GraspCandidate> feasible;
  std::vector<Rejected> rejected;
  std::vector<std::vector<double>> lip(static_cast<std::size_t>(cup.lip_sectors));
  std::vector<char> inner(lip.size());
  std::vector<double> medians;
  for (const std::size_t k : grid.seeds()) {
    GraspCandidate c;
    c.segment = index;
    c.tool = Tool::Suction;
    c.width = cup.diameter;
    // The patch's plane in one pass, about the seed: within a cup's radius the offsets are
    // small, so the sums of their products lose nothing.
    int count = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), up = Eigen::Vector3d::Zero();
    Eigen::Matrix3d products = Eigen::Matrix3d::Zero();
    grid.forEachNear(pts[k], r, [&](std::size_t q) {
      const Eigen::Vector3d d = pts[q] - pts[k];
      if (d.norm() > r) return;
      ++count;
      sum += d;
      products += d * d.transpose();
      up += facing[q];
    });
    if (count < params.suction_min_points) continue;  // an edge or a sliver: no patch
    const Eigen::Vector3d offset = sum / count;
    const Eigen::Matrix3d cov = products - count * offset * offset.transpose();
    Eigen::Vector3d n = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0);
    if (n.dot(up) < 0) n = -n;  // out of the object, towards the camera
    const Eigen::Vector3d centre = pts[k] + offset.dot(n) * n;
    c.pose = approachPose(centre, -n);
    const double tilt = std::acos(std::clamp(n.z(), -1.0, 1.0));
    if (tilt > cup.max_tilt) {
      rejected.push_back({c, Rejected::Steep, tilt});
      continue;
    }
    // The seal as the true-shape check judges it, on sector medians since the seen points
    // are noisy: every sector of the lip within `flatness` of the first it touches, and the
    // whole cup over seen surface of this object.
    const Eigen::Isometry3d local = c.pose.inverse();
    for (auto& l : lip) l.clear();
    std::fill(inner.begin(), inner.end(), 0);
    grid.forEachNear(centre, lip_reach, [&](std::size_t q) {
      if ((pts[q] - centre).squaredNorm() > lip_reach2) return;
      const Eigen::Vector3d p = local * pts[q];
      const double d = p.head<2>().norm();
      if (d > r || d < 0.3 * r || std::abs(p.z()) > 0.5 * cup.reach) return;
      const double a = std::atan2(p.y(), p.x()) + 0.5 * kTwoPi;
      const std::size_t sector = std::min(static_cast<std::size_t>(a / kTwoPi * cup.lip_sectors), lip.size() - 1);
      if (d >= 0.8 * r) lip[sector].push_back(p.z());
      else inner[sector] = 1;
    });
    int unseen = 0;
    medians.clear();
    for (std::size_t j = 0; j < lip.size(); ++j) {
      if (lip[j].empty() || !inner[j]) {
        ++unseen;
        continue;
      }
      medians.push_back(median(lip[j]));
    }
    if (unseen > 0) {
      rejected.push_back({c, Rejected::Unsealed, static_cast<double>(unseen)});
      continue;
    }
    const double contact = *std::min_element(medians.begin(), medians.end());
    double worst = -1e9;
    for (double m : medians) worst = std::max(worst, m - contact);
    if (worst > cup.flatness) {
      rejected.push_back({c, Rejected::Uneven, worst});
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
      c.rejection = collision;
      rejected.push_back({c, Rejected::Blocked, 0});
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
  const auto off = [&](const Rejected& x) { return (x.candidate.pose.translation().head<2>() - centroid).norm(); };
  std::stable_sort(rejected.begin(), rejected.end(), [&](const Rejected& a, const Rejected& b) { return off(a) < off(b); });
  for (std::size_t k = 0; k < rejected.size() && k < static_cast<std::size_t>(params.suction_max); ++k) {
    rejected[k].candidate.rejection = rejected[k].why(cup);
    out.push_back(std::move(rejected[k].candidate));
  }
  return out;
}

}  // namespace pilepick
