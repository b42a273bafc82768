#include "pilepick/pipeline/plan_job.h"

#include <algorithm>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "json_numbers.h"
#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"
#include "pilepick/planning/collision_world.h"
#include "pilepick/planning/free_gripper.h"
#include "pilepick/planning/motion_planner.h"
#include "pilepick/config/planner_config.h"
#include "pilepick/viz/path_drawing.h"
#include "pilepick/viz/png.h"

namespace pilepick {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using json_numbers::number;
using json_numbers::vec;

// How far the gripper may roam beyond what it must reach.
constexpr double kWorkspaceMargin = 0.15;

// The box of a fitted class shape, in the shape's own frame: much tighter than the
// segment's full box.
OrientedBox fittedBox(const ShapeFit& fit) {
  if (!fit.fitted || fit.mesh.vertices.empty()) return {};
  const Eigen::Isometry3d inverse = fit.pose.inverse();
  Eigen::AlignedBox3d local;
  for (const Eigen::Vector3f& v : fit.mesh.vertices) local.extend(inverse * v.cast<double>());
  OrientedBox b;
  b.center = fit.pose * local.center();
  b.size = local.sizes();
  b.rotation = Eigen::Quaterniond(fit.pose.linear());
  return b;
}

}  // namespace

PlanningSetup planningSetup(const DecidedView& view, const PlannerSettings& settings) {
  return planningSetup(view.bin, view.occupancy ? &*view.occupancy : nullptr, view.segments, view.fits, settings);
}

PlanningSetup planningSetup(const std::optional<Bin>& bin, const OccupancyMap* occupancy, const Segments& segments,
                            const ShapeFits& fits, const PlannerSettings& settings) {
  PlanningSetup s;
  s.settings = settings;
  s.scene.occupancy = occupancy;
  s.scene.segments = &segments;
  for (const ShapeFit& fit : fits.fits) s.scene.carried.push_back(fittedBox(fit));
  if (bin) {
    s.scene.fixtures = binFixtures(*bin);
    s.scene.wall_top = wallTop(*bin);
  } else if (occupancy) {
    const Bounds3& b = occupancy->bounds();
    const double top = std::max(CollisionWorld(s.scene, -1).obstacleTop(), b.min.z());
    const Eigen::Vector3d centre = 0.5 * (b.min + b.max);
    s.settings.home.translation() = Eigen::Vector3d(centre.x(), centre.y(), top + 0.25);
    s.settings.drop_off.translation() = Eigen::Vector3d(b.max.x() + 0.15, centre.y(), top + 0.10);
    s.settings.lift_height = top + 0.10;
  }
  Eigen::Vector3d lo = s.settings.home.translation().cwiseMin(s.settings.drop_off.translation());
  Eigen::Vector3d hi = s.settings.home.translation().cwiseMax(s.settings.drop_off.translation());
  if (occupancy) {
    lo = lo.cwiseMin(occupancy->bounds().min);
    hi = hi.cwiseMax(occupancy->bounds().max);
  }
  s.workspace_min = lo - Eigen::Vector3d::Constant(kWorkspaceMargin);
  s.workspace_max = hi + Eigen::Vector3d::Constant(kWorkspaceMargin);
  return s;
}

Path planDecision(const DecidedView& view, const PlanningSetup& setup) {
  return planAction(view.decision.action, view.gripper, setup);
}

Path planAction(const Action& action, const GripperModel& gripper, const PlanningSetup& setup) {
  const FreeGripper robot(gripper, setup.workspace_min, setup.workspace_max);
  return MotionPlanner(robot, gripper, setup.settings).plan(action, setup.scene);
}

std::string encodePlanJson(const Path& path, const DecidedView& view, const PlannerSettings& settings) {
  json j = json::object();
  j["found"] = path.found;
  j["action"] = toString(path.action);
  j["segment"] = path.segment;
  if (path.action == ActionKind::Grasp) j["tool"] = toString(path.tool);
  if (path.action == ActionKind::Sweep) j["drag"] = path.drag;
  if (path.segment >= 0 && path.segment < static_cast<int>(view.segments.size()))
    j["class"] = view.segments[path.segment].class_name;
  j["reason"] = path.reason;
  j["notes"] = path.notes;
  json waypoints = json::array();
  for (const Waypoint& w : path.waypoints) {
    json c = json::array();
    for (double q : w.configuration) c.push_back(number(q));
    waypoints.push_back({{"kind", toString(w.kind)},
                         {"time", number(w.time)},
                         {"pose", json_numbers::positionQuaternion(w.pose)},
                         {"opening", number(w.opening)},
                         {"holding", w.holding},
                         {"configuration", c}});
  }
  j["waypoints"] = waypoints;
  if (path.action == ActionKind::Grasp)
    j["held_box"] = {{"center", vec(path.held_box.center)},
                     {"size", vec(path.held_box.size)},
                     {"quaternion", json_numbers::quaternion(path.held_box.rotation.normalized())},
                     {"frame", "tool"}};
  if (view.occupancy) {
    j["occupancy_resolution"] = number(view.occupancy->resolution());
    // What a viewer checks an octree against: a plan drawn over another scene misleads.
    j["occupancy_occupied_voxels"] = view.occupancy->counts().occupied;
  }
  const GripperModel& g = view.gripper;
  j["gripper"] = {{"max_opening", number(g.max_opening)},         {"finger_width", number(g.finger_width)},
                  {"finger_thickness", number(g.finger_thickness)}, {"finger_length", number(g.finger_length)},
                  {"palm_width", number(g.palm_width)},           {"palm_depth", number(g.palm_depth)},
                  {"palm_height", number(g.palm_height)},         {"approach_clearance", number(g.approach_clearance)},
                  {"suction_diameter", number(g.suction.diameter)}, {"suction_reach", number(g.suction.reach)}};
  j["planner"] = {{"name", settings.planner},
                  {"seed", settings.seed},
                  {"time_limit", number(settings.time_limit)},
                  {"padding", number(settings.padding)},
                  {"contact_padding", number(settings.contact_padding)},
                  {"check_resolution", number(settings.check_resolution)},
                  {"simplify", settings.simplify},
                  {"straight_first", settings.straight_first},
                  {"home", json_numbers::positionQuaternion(settings.home)},
                  {"drop_off", json_numbers::positionQuaternion(settings.drop_off)},
                  {"lift_height", number(settings.lift_height)}};
  const PlanStatistics& st = path.stats;
  j["statistics"] = {{"planning_time", number(st.planning_time)},
                     {"setup_time", number(st.setup_time)},
                     {"validation_time", number(st.validation_time)},
                     {"collision_checks", st.collision_checks},
                     {"planned_motions", st.planned_motions},
                     {"straight_motions", st.straight_motions},
                     {"validator_rejections", st.validator_rejections}};
  return j.dump(2) + "\n";
}

PlanResult runPlanJob(const PlanJob& job) {
  // Everything a user can get wrong is read before anything is computed or written.
  PlannerSettings settings = loadPlannerConfig(job.planner, plannerNames());
  if (job.seed) settings.seed = *job.seed;
  if (!job.decide.perceive.scene.empty()) {
    const Catalog catalog = Catalog::load(job.decide.perceive.catalog);
    const TargetSpec target = targetOf(catalog, job.decide.target);
    const Scene scene = loadScene(job.decide.perceive.scene, catalog);
    const bool present = std::any_of(scene.objects.begin(), scene.objects.end(),
                                     [&](const SceneObject& o) { return o.class_name == target.class_name; });
    if (!present)
      throw InputError(job.decide.perceive.scene, "objects",
                       "no object of class '" + target.class_name + "' in the scene: there is nothing to fetch");
  }
  const DecidedView view = decideView(job.decide);
  const PlanningSetup setup = planningSetup(view, settings);
  PlanResult r;
  r.decision = view.decision;
  r.path = planDecision(view, setup);

  const fs::path out = job.out;
  writeDecision(view, job.out);
  writeFileAtomically(out / "path.ply", encodePathPly(r.path, view.gripper));
  writeFileAtomically(out / "plan.png", encodePng(drawPath(view.rgb, view.camera, view.gripper, r.path)));
  writeFileAtomically(out / "plan.json", encodePlanJson(r.path, view, setup.settings));  // last: the folder is whole
  return r;
}

}  // namespace pilepick
