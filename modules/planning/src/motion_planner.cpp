#include "pilepick/planning/motion_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "free_motion.h"
#include "lift_slab.h"
#include "pilepick/planning/collision_world.h"
#include "pilepick/planning/path_validator.h"

namespace pilepick {
namespace {

using planning_detail::FreeMotion;
using planning_detail::liftSlab;

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? i + 1 == names.size() ? " and " : ", " : "") + names[i];
  return out.empty() ? "nothing it can name" : out;
}

bool touchesFixture(const std::vector<std::string>& contacts, const PlanningScene& scene) {
  for (const std::string& c : contacts)
    for (const Fixture& f : scene.fixtures)
      if (c == f.name) return true;
  return false;
}

std::string millimetres(double m) { return std::to_string(static_cast<long>(std::lround(1000 * m))) + " mm"; }

// Tool poses from a to b, a excluded, b included, so that no point of the robot moves more
// than `step` between two of them (rotations scaled by the robot's reach).
std::vector<Eigen::Isometry3d> straightLine(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double step,
                                            double reach) {
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  const double travel = (b.translation() - a.translation()).norm() + reach * qa.angularDistance(qb);
  const int n = std::max(1, static_cast<int>(std::ceil(travel / step)));
  std::vector<Eigen::Isometry3d> out;
  for (int i = 1; i <= n; ++i) {
    const double u = static_cast<double>(i) / n;
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() = a.translation() + u * (b.translation() - a.translation());
    p.linear() = qa.slerp(u, qb).toRotationMatrix();
    out.push_back(p);
  }
  return out;
}

// The tool at a sweep's start: pointing down, its jaws (tool y) along the sweep (which must
// have a horizontal direction).
Eigen::Isometry3d sweepPose(const SweepAction& sweep) {
  const Eigen::Vector3d dir = Eigen::Vector3d(sweep.direction.x(), sweep.direction.y(), 0).normalized();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(2) = Eigen::Vector3d(0, 0, -1);
  pose.linear().col(1) = dir;
  pose.linear().col(0) = dir.cross(Eigen::Vector3d(0, 0, -1));
  pose.translation() = sweep.start;
  return pose;
}

// Free motions are checked every 2 x padding when that is the longer step: the padded boxes
// at two checked states then cover the unpadded robot between them.
PlannerSettings freeMotionSettings(const PlannerSettings& settings) {
  PlannerSettings s = settings;
  s.check_resolution = std::max(settings.check_resolution, 2 * settings.padding);
  return s;
}

// What a lifted object must clear: the other segments' highest full-box top (stable against
// a voxel more or less; the map's highest obstacle when there are no segments) and the
// bin's walls.
double pileTop(const PlanningScene& scene, const CollisionWorld& world, int grasped) {
  double top = std::isfinite(scene.wall_top) ? scene.wall_top : -std::numeric_limits<double>::infinity();
  if (!scene.segments || scene.segments->empty()) return std::max(top, world.obstacleTop());
  for (std::size_t i = 0; i < scene.segments->size(); ++i) {
    if (static_cast<int>(i) == grasped) continue;
    const OrientedBox& b = (*scene.segments)[i].full_box;
    top = std::max(top, b.center.z() + b.alignedHalfExtent().z());
  }
  return top;
}

// One attempt at a path: the robot's state while moving (jaw opening, what it holds)
// and the checks of its configurations.
class Attempt {
public:
  Attempt(const Robot& robot, const CollisionWorld& world, const PlanningScene& scene, const PlannerSettings& settings)
      : robot_(robot), world_(world), scene_(scene), settings_(settings) {}

  double opening = 0;
  Tool tool = Tool::Jaws;
  const OrientedBox* held = nullptr;  // tool frame

  std::vector<OrientedBox> boxesAt(const Configuration& q) const {
    std::vector<OrientedBox> boxes = robot_.collisionBoxes(q, opening, tool);
    if (held) {
      const Eigen::Isometry3d tcp = robot_.toolPose(q);
      boxes.push_back(held->movedBy(tcp));
    }
    return boxes;
  }
  bool clear(const Configuration& q, Obstacles which, double padding, bool voxel_centres = false) const {
    return !world_.collides(boxesAt(q), which, padding, voxel_centres);
  }
  std::vector<std::string> contacts(const Configuration& q, Obstacles which, double padding) const {
    return world_.contacts(boxesAt(q), which, padding);
  }

  // The straight tool motion from `from` to `to`, checked at every step. Returns the
  // configuration reached at `to`, or sets `blocked_at` (the first configuration that
  // collides) and returns nothing. With `stop_short`, ends at the last clear step instead.
  std::optional<Configuration> straight(const Configuration& from, const Eigen::Isometry3d& to, Obstacles which,
                                        double padding, std::optional<Configuration>& blocked_at,
                                        bool stop_short = false) const {
    Configuration q = from;
    for (const Eigen::Isometry3d& pose : straightLine(robot_.toolPose(from), to, settings_.check_resolution, robot_.reach())) {
      std::optional<Configuration> next = robot_.configurationFor(pose, &q);
      if (!next || !clear(*next, which, padding, /*voxel_centres=*/true)) {
        blocked_at = next ? next : q;
        if (stop_short) return q;
        return std::nullopt;
      }
      q = *next;
    }
    return q;
  }

  // The straight lift of the held object: the gripper checked whole at every step, the
  // object only where it goes (the slab between its top at the grasp and its top now), since
  // where it lies now it touches its support and its neighbours by nature; lifted, all of it
  // must be clear. Sets `problem` and returns nothing when blocked.
  std::optional<Configuration> lift(const Configuration& from, const Eigen::Isometry3d& to, std::string& problem) const {
    const Eigen::Isometry3d start = robot_.toolPose(from);
    const OrientedBox at_grasp = held->movedBy(start);
    Configuration q = from;
    std::optional<Configuration> result;
    problem.clear();
    for (const Eigen::Isometry3d& pose : straightLine(start, to, settings_.check_resolution, robot_.reach())) {
      const std::optional<Configuration> next = robot_.configurationFor(pose, &q);
      if (!next) {
        problem = "the lifted pose lies outside the robot's workspace";
        break;
      }
      const std::vector<OrientedBox> gripper = robot_.collisionBoxes(*next, opening, tool);
      const OrientedBox slab = liftSlab(at_grasp, pose.translation() - start.translation());
      if (world_.collides(gripper, Obstacles::AllButTarget, settings_.contact_padding, /*voxel_centres=*/true)) {
        problem = "going up the gripper meets " +
                  joined(world_.contacts(gripper, Obstacles::AllButTarget, settings_.contact_padding));
        break;
      }
      if (const std::vector<int> met = world_.objectsIn(slab, settings_.contact_padding); !met.empty()) {
        std::vector<std::string> names;
        for (int s : met)
          names.push_back("segment " + std::to_string(s) +
                          (scene_.segments && s < static_cast<int>(scene_.segments->size()) ? " " + (*scene_.segments)[s].class_name : ""));
        problem = "going up the object meets " + joined(names);
        break;
      }
      q = *next;
    }
    if (problem.empty()) result = q;
    // The transfer starts here: the free motions' rule (padding, whole voxels) applies.
    if (result && !clear(*result, Obstacles::AllButTarget, settings_.padding)) {
      problem = "lifted, the gripper or the object still meets " +
                joined(contacts(*result, Obstacles::AllButTarget, settings_.padding));
      result.reset();
    }
    return result;
  }

  FreeMotion free(const Configuration& from, const Configuration& to, Obstacles which, std::uint32_t seed) const {
    const auto valid = [&](const Configuration& q) { return clear(q, which, settings_.padding); };
    return planning_detail::planFreeMotion(robot_, valid, from, to, freeMotionSettings(settings_), seed);
  }

private:
  const Robot& robot_;
  const CollisionWorld& world_;
  const PlanningScene& scene_;
  const PlannerSettings& settings_;
};

void append(Path& path, const std::vector<Configuration>& states, const Robot& robot, WaypointKind kind,
            double opening, bool holding) {
  for (std::size_t i = 1; i < states.size(); ++i)  // the first is the previous waypoint
    path.waypoints.push_back({robot.toolPose(states[i]), states[i], kind, 0, opening, holding});
}

// Times from speeds: free motions at the free speeds, contact motions slowly.
void timeWaypoints(Path& path, const PlannerSettings& s) {
  for (std::size_t k = 1; k < path.waypoints.size(); ++k) {
    Waypoint& w = path.waypoints[k];
    const Waypoint& prev = path.waypoints[k - 1];
    const double d = (w.pose.translation() - prev.pose.translation()).norm();
    const double a = Eigen::Quaterniond(w.pose.linear()).angularDistance(Eigen::Quaterniond(prev.pose.linear()));
    const bool contact = w.kind == WaypointKind::Approach || w.kind == WaypointKind::Lift || w.kind == WaypointKind::Sweep;
    w.time = prev.time + std::max(d / (contact ? s.contact_speed : s.linear_speed), a / s.angular_speed);
  }
}

// How many pre-grasps a grasp tries, each this much farther back along the tool axis (m).
constexpr int kPreGraspTries = 4;
constexpr double kPreGraspStep = 0.05;

std::uint32_t seedOf(std::uint32_t base, int attempt, int motion) {
  return base * 2654435761u + static_cast<std::uint32_t>(attempt) * 97u + static_cast<std::uint32_t>(motion);
}

}  // namespace

std::vector<std::string> plannerNames() { return planning_detail::plannerNames(); }

MotionPlanner::MotionPlanner(const Robot& robot, const GripperModel& gripper, const PlannerSettings& settings)
    : robot_(robot), gripper_(gripper), settings_(settings) {
  if (!planning_detail::knownPlanner(settings.planner))
    throw std::invalid_argument("unknown planner '" + settings.planner + "'");
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(settings.time_limit)) throw std::invalid_argument("time_limit must be > 0");
  if (!(settings.padding >= 0) || !std::isfinite(settings.padding)) throw std::invalid_argument("padding must be >= 0");
  if (!(settings.contact_padding >= 0) || !std::isfinite(settings.contact_padding))
    throw std::invalid_argument("contact_padding must be >= 0");
  if (!positive(settings.check_resolution)) throw std::invalid_argument("check_resolution must be > 0");
  if (!positive(settings.linear_speed) || !positive(settings.angular_speed) || !positive(settings.contact_speed))
    throw std::invalid_argument("speeds must be > 0");
}

Path MotionPlanner::plan(const Action& action, const PlanningScene& scene) const {
  const auto t0 = std::chrono::steady_clock::now();
  Path path;
  path.action = action.kind;
  path.drag = action.kind == ActionKind::Sweep && action.sweep.drag;
  path.stats.planner = settings_.planner;
  if (action.kind == ActionKind::None) {
    path.reason = "nothing to plan: " + (action.reason.empty() ? std::string("no action") : action.reason);
    return path;
  }
  const int target = action.kind == ActionKind::Grasp ? action.grasp.segment : -1;
  const CollisionWorld world(scene, target);
  const double setup_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const PathValidator validator(scene, gripper_);
  Attempt attempt(robot_, world, scene, settings_);
  const std::optional<Configuration> home = robot_.configurationFor(settings_.home);
  const auto finish = [&](Path p) {
    p.stats.collision_checks = world.checks();
    p.stats.setup_time = setup_time;
    p.stats.planning_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return p;
  };
  if (!home) {
    path.reason = "no home: the home pose lies outside the robot's workspace";
    return finish(path);
  }

  // Each try returns a path (found or with its reason); free-motion and validation
  // statistics accumulate over tries.
  PlanStatistics stats = path.stats;
  const auto freeMotion = [&](Path& p, const Configuration& from, const Configuration& to, Obstacles which,
                              std::uint32_t seed, WaypointKind kind, const char* what) {
    const FreeMotion m = attempt.free(from, to, which, seed);
    (m.straight ? stats.straight_motions : stats.planned_motions) += m.found;
    if (!m.found) {
      p.reason = std::string("no path ") + what + ": " + m.reason;
      return false;
    }
    append(p, m.states, robot_, kind, attempt.opening, attempt.held != nullptr);
    return true;
  };
  const auto validated = [&](Path& p) {
    timeWaypoints(p, settings_);
    const auto v0 = std::chrono::steady_clock::now();
    const std::string problem = validator.check(p);
    stats.validation_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - v0).count();
    if (problem.empty()) return true;
    ++stats.validator_rejections;
    p.found = false;
    p.reason = "the independent check refused the planned path: " + problem;
    return false;
  };

  std::vector<Path> tries;
  if (action.kind == ActionKind::Grasp) {
    const GraspAction& g = action.grasp;
    std::vector<GraspCandidate> candidates;
    for (const GraspCandidate& c : g.candidates)
      if (c.feasible) candidates.push_back(c);
    if (candidates.empty()) {
      GraspCandidate c;
      c.segment = g.segment, c.pose = g.pose, c.opening = g.opening, c.width = g.opening;
      candidates.push_back(c);
    }
    OrientedBox held;
    if (scene.segments && g.segment >= 0 && g.segment < static_cast<int>(scene.segments->size()))
      held = (*scene.segments)[g.segment].full_box;
    if (g.segment >= 0 && g.segment < static_cast<int>(scene.carried.size()) && scene.carried[g.segment].size.prod() > 0)
      held = scene.carried[g.segment];
    if (candidates.size() > static_cast<std::size_t>(settings_.grasp_candidates))
      candidates.resize(static_cast<std::size_t>(settings_.grasp_candidates));
    for (std::size_t ci = 0; ci < candidates.size(); ++ci) {
      const GraspCandidate& c = candidates[ci];
      Path p = path;
      p.segment = g.segment;
      p.tool = c.tool;
      p.held_box = held.movedBy(c.pose.inverse());
      tries.push_back(p);
      Path& t = tries.back();
      attempt.opening = c.tool == Tool::Suction ? 0.0 : c.opening;
      attempt.tool = c.tool;
      attempt.held = nullptr;
      if (c.tool == Tool::Suction && !gripper_.suction.present()) {
        t.reason = "no suction cup: the grasp needs one and the hand has none";
        continue;
      }
      if (c.tool == Tool::Jaws && c.opening > gripper_.max_opening + 1e-9) {
        t.reason = "the opening is too small: the grasp needs " + millimetres(c.opening) + ", the jaws open " +
                   millimetres(gripper_.max_opening);
        continue;
      }
      if (!attempt.clear(*home, Obstacles::All, settings_.padding)) {
        t.reason = "no path from home: the gripper at home meets " + joined(attempt.contacts(*home, Obstacles::All, settings_.padding));
        break;  // the same for every candidate
      }
      // The pre-grasp backs off along the tool axis until the free-motion rule holds there:
      // a tall neighbour's side or shadow often comes within the padding right behind the
      // grasp, where the contact rule of the straight approach still lets the hand pass. The
      // stretch back to the nearest pre-grasp keeps out of the target's own voxels too.
      const Eigen::Isometry3d nearest = c.pose * Eigen::Translation3d(0, 0, -gripper_.approach_clearance);
      std::optional<Configuration> q_pre;
      for (int k = 1; k <= kPreGraspTries && !q_pre; ++k) {
        const double behind = gripper_.approach_clearance + (k - 1) * kPreGraspStep;
        const std::optional<Configuration> q = robot_.configurationFor(c.pose * Eigen::Translation3d(0, 0, -behind));
        if (!q) {
          if (k == 1) t.reason = "no collision-free pre-grasp: it lies outside the robot's workspace";
          break;
        }
        if (!attempt.clear(*q, Obstacles::All, settings_.padding)) {
          if (k == 1)
            t.reason = "no collision-free pre-grasp: the gripper there meets " +
                       joined(attempt.contacts(*q, Obstacles::All, settings_.padding));
          continue;
        }
        std::optional<Configuration> stopped;
        if (k == 1 || attempt.straight(*q, nearest, Obstacles::All, settings_.contact_padding, stopped)) q_pre = q;
      }
      if (!q_pre) continue;
      t.reason.clear();
      std::optional<Configuration> blocked;
      const std::optional<Configuration> q_grasp =
          attempt.straight(*q_pre, c.pose, Obstacles::AllButTarget, settings_.contact_padding, blocked);
      if (!q_grasp) {
        const auto who = blocked ? attempt.contacts(*blocked, Obstacles::AllButTarget, settings_.contact_padding)
                                 : std::vector<std::string>{};
        t.reason = touchesFixture(who, scene) ? "the target lies against a wall: on the approach the fingers meet " + joined(who)
                                              : "the approach column is blocked: the fingers meet " + joined(who);
        continue;
      }
      // Jaws closed on the object (or the cup sealed on it): it travels with the tool from here on.
      const double closed = c.tool == Tool::Suction ? 0.0 : std::clamp(c.width, 0.0, c.opening);
      attempt.opening = closed;
      attempt.held = &t.held_box;
      // Up until the object's lowest point clears the pile by 2 cm, and at least to
      // lift_height: a long object hangs far below the tool.
      Eigen::Isometry3d lifted = c.pose;
      {
        const OrientedBox carried = t.held_box.movedBy(c.pose);
        const double below = c.pose.translation().z() - (carried.center.z() - carried.alignedHalfExtent().z());
        lifted.translation().z() = std::max({settings_.lift_height, c.pose.translation().z() + 0.02,
                                             pileTop(scene, world, g.segment) + 0.02 + below});
      }
      std::string lift_problem;
      const std::optional<Configuration> q_lift = attempt.lift(*q_grasp, lifted, lift_problem);
      if (!q_lift) {
        t.reason = "the lift is blocked: " + lift_problem;
        continue;
      }
      const std::optional<Configuration> q_drop = robot_.configurationFor(settings_.drop_off);
      if (!q_drop || !attempt.clear(*q_drop, Obstacles::AllButTarget, settings_.padding)) {
        t.reason = q_drop ? "the drop-off is blocked: there the gripper or the object meets " +
                                joined(attempt.contacts(*q_drop, Obstacles::AllButTarget, settings_.padding))
                          : "the drop-off lies outside the robot's workspace";
        break;
      }
      // The planned motions last: the checks above are cheap and fail first.
      const double open = attempt.opening = c.tool == Tool::Suction ? 0.0 : c.opening;
      t.waypoints.push_back({settings_.home, *home, WaypointKind::Start, 0, open, false});
      attempt.held = nullptr;
      if (!freeMotion(t, *home, *q_pre, Obstacles::All, seedOf(settings_.seed, ci, 0), WaypointKind::Free,
                      "from home to the pre-grasp"))
        continue;
      t.waypoints.push_back({c.pose, *q_grasp, WaypointKind::Approach, 0, open, false});
      t.waypoints.push_back({robot_.toolPose(*q_lift), *q_lift, WaypointKind::Lift, 0, closed, true});
      attempt.opening = closed;
      attempt.held = &t.held_box;
      if (!freeMotion(t, *q_lift, *q_drop, Obstacles::AllButTarget, seedOf(settings_.seed, ci, 1),
                      WaypointKind::Transfer, "from the lift to the drop-off"))
        continue;
      t.found = true;
      if (validated(t)) {
        t.stats = stats;
        return finish(t);
      }
    }
  } else {
    const SweepAction& s = action.sweep;
    tries.push_back(path);
    Path& t = tries.back();
    attempt.opening = 0;  // jaws closed: the fingers push as one
    const Eigen::Isometry3d start = sweepPose(s);
    Eigen::Isometry3d above = start, end = start;
    above.translation().z() = std::max(settings_.lift_height, s.start.z() + gripper_.approach_clearance);
    end.translation() = Eigen::Vector3d(s.end.x(), s.end.y(), s.start.z());
    const std::optional<Configuration> q_above = robot_.configurationFor(above);
    std::optional<Configuration> blocked;
    if (!(Eigen::Vector2d(s.direction.x(), s.direction.y()).norm() > 1e-9)) {
      t.reason = "no sweep direction: the sweep line has no horizontal extent";
    } else if (!attempt.clear(*home, Obstacles::All, settings_.padding)) {
      t.reason = "no path from home: the gripper at home meets " + joined(attempt.contacts(*home, Obstacles::All, settings_.padding));
    } else if (!q_above || !attempt.clear(*q_above, Obstacles::All, settings_.padding)) {
      t.reason = q_above ? "no collision-free pose above the sweep start: the gripper there meets " +
                               joined(attempt.contacts(*q_above, Obstacles::All, settings_.padding))
                         : "the sweep start lies outside the robot's workspace";
    } else if (const auto q_down = attempt.straight(*q_above, start, Obstacles::FixturesOnly, settings_.contact_padding, blocked);
               !q_down) {
      t.reason = "the sweep start is too close to a fixture: going down the gripper meets " +
                 joined(blocked ? attempt.contacts(*blocked, Obstacles::FixturesOnly, settings_.contact_padding)
                                : std::vector<std::string>{});
    } else {
      const Configuration q_end = *attempt.straight(*q_down, end, Obstacles::FixturesOnly, settings_.contact_padding, blocked,
                                                   /*stop_short=*/true);
      const double swept = (robot_.toolPose(q_end).translation() - s.start).norm();
      Eigen::Isometry3d up = robot_.toolPose(q_end);
      up.translation().z() = above.translation().z();
      std::optional<Configuration> up_blocked;
      const auto q_up = attempt.straight(q_end, up, Obstacles::FixturesOnly, settings_.contact_padding, up_blocked);
      if (swept < settings_.check_resolution) {
        t.reason = blocked ? "the sweep line runs into " +
                                 joined(attempt.contacts(*blocked, Obstacles::FixturesOnly, settings_.contact_padding)) +
                                 " at once"
                           : "the sweep line is shorter than one check step";
      } else if (!q_up) {
        t.reason = "no retreat from the sweep's end: going up the gripper meets " +
                   joined(attempt.contacts(*up_blocked, Obstacles::FixturesOnly, settings_.contact_padding));
      } else {
        t.waypoints.push_back({settings_.home, *home, WaypointKind::Start, 0, 0, false});
        if (freeMotion(t, *home, *q_above, Obstacles::All, seedOf(settings_.seed, 0, 0), WaypointKind::Free,
                       "from home to above the sweep start")) {
          t.waypoints.push_back({start, *q_down, WaypointKind::Approach, 0, 0, false});
          t.waypoints.push_back({robot_.toolPose(q_end), q_end, WaypointKind::Sweep, 0, 0, false});
          t.waypoints.push_back({up, *q_up, WaypointKind::Lift, 0, 0, false});
          if (blocked) {
            const double short_by = (end.translation() - robot_.toolPose(q_end).translation()).norm();
            t.notes.push_back("the sweep stops " + millimetres(short_by) + " short of its end: further on the gripper meets " +
                              joined(attempt.contacts(*blocked, Obstacles::FixturesOnly, settings_.contact_padding)));
          }
          t.found = true;
          if (validated(t)) {
            t.stats = stats;
            return finish(t);
          }
        }
      }
    }
  }
  // No try succeeded: the decided candidate's reason comes first.
  Path failed = tries.empty() ? path : tries.front();
  failed.found = false;
  failed.waypoints.clear();
  if (tries.size() > 1) failed.reason += " (and " + std::to_string(tries.size() - 1) + " other grasps failed too)";
  failed.stats = stats;
  return finish(failed);
}

bool MotionPlanner::benchmarkFreeMotion(const Action& action, const PlanningScene& scene,
                                        const std::vector<std::string>& planners, int runs, const std::string& name,
                                        const std::string& log_file) const {
  if (action.kind == ActionKind::None) return false;
  const bool grasp = action.kind == ActionKind::Grasp;
  const CollisionWorld world(scene, grasp ? action.grasp.segment : -1);
  Attempt attempt(robot_, world, scene, settings_);
  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
  if (grasp) {
    attempt.opening = action.grasp.tool == Tool::Suction ? 0.0 : action.grasp.opening;
    attempt.tool = action.grasp.tool;
    goal = action.grasp.pose * Eigen::Translation3d(0, 0, -gripper_.approach_clearance);
  } else {
    goal = sweepPose(action.sweep);
    goal.translation().z() = std::max(settings_.lift_height, action.sweep.start.z() + gripper_.approach_clearance);
  }
  const std::optional<Configuration> from = robot_.configurationFor(settings_.home), to = robot_.configurationFor(goal);
  if (!from || !to || !attempt.clear(*from, Obstacles::All, settings_.padding) ||
      !attempt.clear(*to, Obstacles::All, settings_.padding))
    return false;
  const auto valid = [&](const Configuration& q) { return attempt.clear(q, Obstacles::All, settings_.padding); };
  planning_detail::benchmarkFreeMotion(robot_, valid, *from, *to, freeMotionSettings(settings_), planners, runs, name,
                                       log_file);
  return true;
}

}  // namespace pilepick
