#pragma once
/// \file
/// \brief A second opinion on every path: the gripper's boxes swept along it in small steps
/// against the occupancy's voxels and the fixtures, by code that shares nothing with the
/// planner's checker (no FCL, no OMPL).
#include <string>

#include "pilepick/core/gripper.h"
#include "pilepick/core/path.h"
#include "pilepick/planning/planning_scene.h"

namespace pilepick {

/// \brief Re-checks a path as the robot would move along it.
///
/// Between two waypoints the tool pose is interpolated (position linearly, rotation by
/// slerp) in steps of at most `max_step` metres and `max_angle` radians. At each step the
/// palm, the fingers and the held object (when holding) are tested, unpadded, against the
/// fixtures (an exact separating-axis test of two boxes) and against the map (a voxel
/// counts when its centre lies in a box, the rule grasp estimation uses). What counts
/// depends on the waypoint's kind: free motions avoid every obstacle; the approach, the
/// lift and the transfer of a grasp may meet the grasped segment's own voxels; a sweep's
/// approach, sweep and lift may meet any object, never a fixture.
class PathValidator {
public:
  PathValidator(const PlanningScene& scene, const GripperModel& gripper, double max_step = 0.002,
                double max_angle = 0.0174533);

  /// \brief Empty when the path is clear, else the first problem: "waypoint K (kind) ...".
  std::string check(const Path& path) const;

private:
  PlanningScene scene_;
  GripperModel gripper_;
  double max_step_, max_angle_;
};

}  // namespace pilepick
