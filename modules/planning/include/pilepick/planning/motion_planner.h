#pragma once
/// \file
/// \brief Collision-free motions for the decision-maker's grasp or sweep: sampling-based
/// free motions (OMPL) between straight, densely checked contact motions, every path
/// re-checked by an independent validator before it is returned.
#include <string>
#include <vector>

#include "pilepick/core/action.h"
#include "pilepick/core/gripper.h"
#include "pilepick/core/path.h"
#include "pilepick/core/planner_settings.h"
#include "pilepick/planning/planning_scene.h"
#include "pilepick/planning/robot.h"

namespace pilepick {

/// \brief Plans the motion of one action.
///
/// A grasp: home -> pre-grasp (`approach_clearance` behind the grasp along the tool axis),
/// planned; the straight approach with open jaws; the jaws close on the object, whose
/// segment box is attached to the tool; the straight lift to `lift_height`; the transfer
/// with the object to the drop-off, planned. The grasped segment's voxels are obstacles
/// only until the approach begins. When the decided candidate has no path, the other
/// feasible candidates are tried in their order.
///
/// A sweep: home -> above the sweep start, planned, jaws closed; straight down to the sweep
/// height; along the sweep line; straight up. Objects may be pushed from the descent on;
/// walls, floor and table are never touched: a line that would reach a wall stops short.
///
/// Free motions try the straight line first (settings.straight_first), then the planner
/// named in the settings; the result is shortened by shortcuts (settings.simplify).
class MotionPlanner {
public:
  /// Throws std::invalid_argument on settings the planner cannot use (unknown planner,
  /// negative time limit, padding or resolution).
  MotionPlanner(const Robot& robot, const GripperModel& gripper, const PlannerSettings& settings);

  /// \brief The path of `action` in `scene`; when none is found, `reason` says why.
  Path plan(const Action& action, const PlanningScene& scene) const;

  /// \brief The free motion of `action` (home to its best pre-grasp, or to above its sweep
  /// start) through OMPL's own benchmark (ompl::tools::Benchmark) with each of `planners`,
  /// `runs` times, its log written to `log_file` (Debian's ompl_benchmark_statistics turns
  /// logs into the database Planner Arena plots). False when the action has no such motion
  /// (none, or its ends collide).
  bool benchmarkFreeMotion(const Action& action, const PlanningScene& scene, const std::vector<std::string>& planners,
                           int runs, const std::string& name, const std::string& log_file) const;

  /// \brief The settings in use.
  const PlannerSettings& settings() const { return settings_; }

private:
  const Robot& robot_;
  GripperModel gripper_;
  PlannerSettings settings_;
};

/// \brief The planner names PlannerSettings::planner accepts (OMPL's geometric planners).
std::vector<std::string> plannerNames();

}  // namespace pilepick
