#include "pilepick/evaluate/path_truth.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_map>

#include "pilepick/core/mesh_sampling.h"

namespace pilepick {
namespace {

constexpr double kMaxStep = 0.002;
constexpr double kMaxAngle = 0.0174533;

// Surface samples binned in 2 cm cells, each with the mesh it came from.
class SampleGrid {
public:
  explicit SampleGrid(double cell) : cell_(cell) {}
  void add(const std::vector<Eigen::Vector3d>& points, int owner) {
    for (const auto& p : points) cells_[key(p)].push_back({p, owner});
  }
  // The owners of samples inside `box`, in the order met; `accept` filters owners.
  template <class Accept>
  std::optional<int> firstInside(const OrientedBox& box, const Accept& accept) const {
    const Eigen::Matrix3d r = box.rotation.normalized().toRotationMatrix();
    const Eigen::Vector3d half = 0.5 * box.size, reach = r.cwiseAbs() * half;
    const Eigen::Vector3d lo = box.center - reach, hi = box.center + reach;
    for (long x = index(lo.x()); x <= index(hi.x()); ++x)
      for (long y = index(lo.y()); y <= index(hi.y()); ++y)
        for (long z = index(lo.z()); z <= index(hi.z()); ++z) {
          const auto it = cells_.find(pack(x, y, z));
          if (it == cells_.end()) continue;
          for (const Sample& s : it->second) {
            if (!accept(s.owner)) continue;
            const Eigen::Vector3d local = r.transpose() * (s.point - box.center);
            if ((local.cwiseAbs() - half).maxCoeff() <= 0) return s.owner;
          }
        }
    return std::nullopt;
  }

private:
  struct Sample {
    Eigen::Vector3d point;
    int owner;
  };
  long index(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static long long pack(long x, long y, long z) {
    return ((static_cast<long long>(x) & 0x1FFFFF) << 42) | ((static_cast<long long>(y) & 0x1FFFFF) << 21) |
           (static_cast<long long>(z) & 0x1FFFFF);
  }
  long long key(const Eigen::Vector3d& p) const { return pack(index(p.x()), index(p.y()), index(p.z())); }
  double cell_;
  std::unordered_map<long long, std::vector<Sample>> cells_;
};

}  // namespace

PathTruth checkPathOnTruth(const Path& path, const GripperModel& gripper, int grasped,
                           const std::vector<TriangleMesh>& objects, const std::vector<OrientedBox>& fixtures,
                           double spacing) {
  SampleGrid grid(0.02);
  for (std::size_t i = 0; i < objects.size(); ++i) grid.add(sampleSurface(objects[i], spacing), static_cast<int>(i));
  // The carried object's true surface, moved with the tool from the grasp on.
  const std::vector<Eigen::Vector3d> carried = grasped >= 0 && grasped < static_cast<int>(objects.size())
                                                   ? sampleSurface(objects[grasped], 2 * spacing)
                                                   : std::vector<Eigen::Vector3d>{};
  Eigen::Isometry3d grasp_pose = Eigen::Isometry3d::Identity();
  for (std::size_t k = 1; k < path.waypoints.size(); ++k)
    if (path.waypoints[k].holding) {
      grasp_pose = path.waypoints[k - 1].pose;
      break;
    }
  const bool sweep = path.action == ActionKind::Sweep;
  PathTruth truth;
  const auto& wps = path.waypoints;
  for (std::size_t k = 1; k < wps.size() && !truth.touches; ++k) {
    const Waypoint &from = wps[k - 1], &to = wps[k];
    const bool objects_count = !sweep || to.kind == WaypointKind::Free;
    const auto forbidden = [&](int owner) { return objects_count && owner != grasped; };
    const Eigen::Vector3d p0 = from.pose.translation(), p1 = to.pose.translation();
    const Eigen::Quaterniond q0(from.pose.linear()), q1(to.pose.linear());
    const int steps = std::max(1, static_cast<int>(std::ceil(
                                      std::max((p1 - p0).norm() / kMaxStep, q0.angularDistance(q1) / kMaxAngle))));
    for (int s = 1; s <= steps; ++s) {
      const double u = static_cast<double>(s) / steps;
      Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
      tcp.translation() = p0 + u * (p1 - p0);
      tcp.linear() = q0.slerp(u, q1).toRotationMatrix();
      const std::vector<OrientedBox> boxes = gripper.boxes(tcp, to.opening, sweep ? Tool::Jaws : path.tool);
      // Carried to the drop-off, the true object may not meet a fixture either (on the lift
      // it rises along the walls it lay against).
      if (to.holding && to.kind == WaypointKind::Transfer && !truth.touches) {
        const Eigen::Isometry3d moved = tcp * grasp_pose.inverse();
        for (const Eigen::Vector3d& p : carried) {
          const Eigen::Vector3d q = moved * p;
          if (std::none_of(fixtures.begin(), fixtures.end(), [&](const OrientedBox& f) { return f.contains(q); })) continue;
          truth.touches = true;
          truth.fixture = true;
          truth.waypoint = static_cast<int>(k);
          truth.what = "the carried object meets a fixture on the way to waypoint " + std::to_string(k) + " (transfer)";
          break;
        }
        if (truth.touches) break;
      }
      for (const OrientedBox& b : boxes) {
        std::optional<int> hit;
        for (const OrientedBox& f : fixtures)
          if (!hit && boxesOverlap(b, f)) hit = -1;
        if (!hit) hit = grid.firstInside(b, forbidden);
        if (!hit) continue;
        truth.touches = true;
        truth.object = *hit;
        truth.fixture = *hit < 0;
        truth.waypoint = static_cast<int>(k);
        truth.what = (*hit < 0 ? std::string("a fixture") : "object " + std::to_string(*hit)) + " on the way to waypoint " +
                     std::to_string(k) + " (" + toString(to.kind) + ")";
        break;
      }
      if (truth.touches) break;
    }
  }
  return truth;
}

}  // namespace pilepick
