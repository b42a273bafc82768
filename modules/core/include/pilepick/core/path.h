#pragma once
/// \file
/// \brief What planning hands to execution: the tool's waypoints for one grasp or sweep,
/// each with how it is reached, and why there is no path when there is none.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "pilepick/core/action.h"
#include "pilepick/core/oriented_box.h"

namespace pilepick {

/// \brief How the robot moves from the previous waypoint to this one.
enum class WaypointKind {
  Start,     ///< the first waypoint: where the robot is
  Free,      ///< a planned motion through free space (gripper empty)
  Approach,  ///< straight along the tool axis, into the grasp or down to the sweep height
  Lift,      ///< straight up, holding the object (grasp) or retreating (sweep)
  Transfer,  ///< a planned motion holding the object, to the drop-off
  Sweep      ///< along the sweep line with closed jaws, pushing what it meets
};

/// \brief "start", "free", "approach", "lift", "transfer" or "sweep".
inline const char* toString(WaypointKind k) {
  switch (k) {
    case WaypointKind::Start: return "start";
    case WaypointKind::Free: return "free";
    case WaypointKind::Approach: return "approach";
    case WaypointKind::Lift: return "lift";
    case WaypointKind::Transfer: return "transfer";
    case WaypointKind::Sweep: return "sweep";
  }
  return "free";
}

/// \brief One pose of the tool on a path.
struct Waypoint {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< world_T_tcp (see GripperModel)
  std::vector<double> configuration;  ///< the robot's own coordinates at this pose
  WaypointKind kind = WaypointKind::Start;
  double time = 0;      ///< seconds from the start of the path
  double opening = 0;   ///< jaw opening while moving to this waypoint (m)
  bool holding = false; ///< the grasped object moves with the tool
};

/// \brief How a path was found, for people and benchmarks.
struct PlanStatistics {
  std::string planner;          ///< the OMPL planner of the free motions
  double planning_time = 0;     ///< s, the whole motion (free motions, straight segments, validation)
  double setup_time = 0;        ///< s, of which building the collision world (the map's octrees)
  double validation_time = 0;   ///< s, of which the independent validator
  long collision_checks = 0;    ///< states the planner's checker tested
  int planned_motions = 0;      ///< free motions that needed the sampling planner
  int straight_motions = 0;     ///< free motions the straight line already solved
  int validator_rejections = 0; ///< paths the validator refused: each one is a bug to look at
};

/// \brief A motion for one action, or why there is none.
struct Path {
  bool found = false;
  ActionKind action = ActionKind::None;
  int segment = -1;          ///< the grasped segment (grasp only)
  Tool tool = Tool::Jaws;    ///< what holds it (grasp only); a sweep pushes with the closed jaws
  bool drag = false;         ///< a sweep pressing on an object's top (SweepAction::drag)
  std::string reason;        ///< "kind: details" when not found
  std::vector<std::string> notes;  ///< what people should know of a found path (a sweep cut short)
  std::vector<Waypoint> waypoints;
  OrientedBox held_box;      ///< the grasped object in the tool frame (grasp only)
  PlanStatistics stats;
};

}  // namespace pilepick
