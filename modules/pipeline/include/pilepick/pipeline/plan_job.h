#pragma once
/// \file
/// \brief `pilepick plan`: perceive, decide and plan the collision-free motion of the
/// decided grasp or sweep, on a scene or on a perception folder.
#include <optional>
#include <string>

#include "pilepick/core/path.h"
#include "pilepick/core/planner_settings.h"
#include "pilepick/pipeline/decide_job.h"
#include "pilepick/planning/planning_scene.h"

namespace pilepick {

/// \brief What to plan for.
struct PlanJob {
  DecideJob decide;                    ///< the scene or perception folder, the target, the gripper
  std::string planner;                 ///< planner YAML (configs/planner.yaml)
  std::optional<std::uint32_t> seed;   ///< overrides the planner file's seed
  std::string out;
};

/// \brief The settings and scene a view is planned with. A view without a bin (a recorded
/// cloud) has no fixtures, and home, drop-off and lift height are placed relative to its
/// obstacles: home 25 cm over the highest one, the drop-off beside the map.
struct PlanningSetup {
  PlannerSettings settings;
  PlanningScene scene;
  Eigen::Vector3d workspace_min = Eigen::Vector3d::Zero(), workspace_max = Eigen::Vector3d::Zero();
};

/// \brief The planning setup of `view` (pointers into it) with `settings` as configured.
PlanningSetup planningSetup(const DecidedView& view, const PlannerSettings& settings);

/// \brief The same from the parts of a view (pointers into them): the bin when known, the
/// occupancy, the segments and the class shapes fitted to them.
PlanningSetup planningSetup(const std::optional<Bin>& bin, const OccupancyMap* occupancy, const Segments& segments,
                            const ShapeFits& fits, const PlannerSettings& settings);

/// \brief Plans the view's decided action with the free-flying gripper.
Path planDecision(const DecidedView& view, const PlanningSetup& setup);

/// \brief Plans `action` with the free-flying gripper `gripper`.
Path planAction(const Action& action, const GripperModel& gripper, const PlanningSetup& setup);

/// \brief plan.json: the action, the waypoints (pose, kind, time, opening, holding), the
/// planner's settings and statistics, and the reason when there is no path.
std::string encodePlanJson(const Path& path, const DecidedView& view, const PlannerSettings& settings);

/// \brief What a plan run made.
struct PlanResult {
  Decision decision;
  Path path;
};

/// \brief Decides and plans; writes decision.json, decision.png, plan.json, path.ply and
/// plan.png into `job.out`.
PlanResult runPlanJob(const PlanJob& job);

}  // namespace pilepick
