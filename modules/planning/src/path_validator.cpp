#include "pilepick/planning/path_validator.h"

#include "lift_slab.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pilepick {

PathValidator::PathValidator(const PlanningScene& scene, const GripperModel& gripper, double max_step,
                             double max_angle)
    : scene_(scene), gripper_(gripper), max_step_(max_step), max_angle_(max_angle) {}

std::string PathValidator::check(const Path& path) const {
  const bool sweep = path.action == ActionKind::Sweep;
  const auto& wps = path.waypoints;
  for (std::size_t k = 1; k < wps.size(); ++k) {
    const Waypoint &from = wps[k - 1], &to = wps[k];
    const Eigen::Vector3d p0 = from.pose.translation(), p1 = to.pose.translation();
    const Eigen::Quaterniond q0(from.pose.linear()), q1(to.pose.linear());
    const int steps = std::max(1, static_cast<int>(std::ceil(std::max((p1 - p0).norm() / max_step_,
                                                                      q0.angularDistance(q1) / max_angle_))));
    // Which map voxels may be touched on the way to `to`.
    const bool map_free = sweep && to.kind != WaypointKind::Free;
    const bool own_allowed = !sweep && (to.kind == WaypointKind::Approach || to.kind == WaypointKind::Lift ||
                                        to.kind == WaypointKind::Transfer);
    const int ignore = own_allowed ? path.segment : -1;
    for (int s = 1; s <= steps; ++s) {
      const double u = static_cast<double>(s) / steps;
      Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
      tcp.translation() = p0 + u * (p1 - p0);
      tcp.linear() = q0.slerp(u, q1).toRotationMatrix();
      std::vector<std::pair<const char*, OrientedBox>> parts;
      for (const GripperModel::Part& part : gripper_.parts(tcp, to.opening, sweep ? Tool::Jaws : path.tool))
        parts.push_back({part.name, part.box});
      if (to.holding) {
        // Lifted, the object is tested where it goes: above its own top when the lift began
        // (where it lay, it touches its support and neighbours).
        const bool lifting = to.kind == WaypointKind::Lift;
        const Eigen::Isometry3d& at = lifting ? from.pose : tcp;
        OrientedBox held = path.held_box.movedBy(at);
        if (lifting) held = planning_detail::liftSlab(held, tcp.translation() - p0);
        parts.push_back({lifting ? "lifted object" : "held object", held});
      }
      for (const auto& [part, box] : parts) {
        std::string hit;
        // A lifted object rises along the walls it lies against (fixtures, and the map's
        // unlabelled voxels of their surfaces): only other objects stop it.
        if (std::string(part) == "lifted object") {
          const std::vector<int> who = scene_.occupancy ? scene_.occupancy->occupants(box, ignore) : std::vector<int>{};
          if (!who.empty()) hit = "segment " + std::to_string(who.front());
        } else {
          for (const Fixture& f : scene_.fixtures)
            if (boxesOverlap(box, f.box)) hit = f.name;
        }
        if (hit.empty() && !map_free && scene_.occupancy && std::string(part) != "lifted object" &&
            scene_.occupancy->blockedBelow(box, ignore, scene_.wall_top)) {
          const std::vector<int> who = scene_.occupancy->occupants(box, ignore);
          hit = who.empty() ? "unseen space" : "segment " + std::to_string(who.front());
        }
        if (!hit.empty()) {
          std::ostringstream out;
          out << "waypoint " << k << " (" << toString(to.kind) << "): the " << part << " meets " << hit << " at "
              << static_cast<int>(std::lround(100 * u)) << " % of the way";
          return out.str();
        }
      }
    }
  }
  return {};
}

}  // namespace pilepick
