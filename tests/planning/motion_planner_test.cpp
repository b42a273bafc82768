#include "pilepick/planning/motion_planner.h"


#include <gtest/gtest.h>

#include "box_world.h"
#include "pilepick/planning/free_gripper.h"

namespace pilepick {
namespace {

using testing::BoxWorld;
using testing::topDown;

const Eigen::Vector3d kWorkspaceMin(-0.6, -0.5, -0.05), kWorkspaceMax(0.6, 0.5, 0.7);

struct Query {
  BoxWorld world;
  GripperModel gripper;
  PlannerSettings settings;
  std::optional<OccupancyMap> map;
  PlanningScene scene;

  Path plan(const Action& action) {
    map.emplace(world.map());
    scene.occupancy = &*map;
    scene.segments = &world.segments;
    if (scene.fixtures.empty()) scene.fixtures = binFixtures(Bin{});
    const FreeGripper robot(gripper, kWorkspaceMin, kWorkspaceMax);
    return MotionPlanner(robot, gripper, settings).plan(action, scene);
  }
};

// A grasp of segment `s` from straight above, the fingertips `depth` below its top, the
// jaws closing along world x with 5 mm of slack a side.
Action graspOf(const BoxWorld& w, int s, double depth = 0.02, double yaw = 0) {
  const Segment& seg = w.segments[s];
  Action a;
  a.kind = ActionKind::Grasp;
  a.grasp.segment = s;
  a.grasp.pose = topDown(seg.top - Eigen::Vector3d(0, 0, depth), yaw);
  const double width = yaw == 0 ? seg.full_box.size.x() : seg.full_box.size.y();
  a.grasp.opening = width + 0.01;
  GraspCandidate c;
  c.segment = s, c.pose = a.grasp.pose, c.opening = a.grasp.opening, c.width = width, c.feasible = true;
  a.grasp.candidates = {c};
  return a;
}

std::vector<WaypointKind> kinds(const Path& p) {
  std::vector<WaypointKind> out;
  for (const Waypoint& w : p.waypoints) out.push_back(w.kind);
  return out;
}

TEST(MotionPlanner, AGraspInFreeSpaceIsStraightFromHomeToTheDropOff) {
  Query f;
  const int box = f.world.object({-0.015, -0.03, 0}, {0.015, 0.03, 0.06});
  const Path p = f.plan(graspOf(f.world, box));
  ASSERT_TRUE(p.found) << p.reason;
  EXPECT_EQ(kinds(p), (std::vector<WaypointKind>{WaypointKind::Start, WaypointKind::Free, WaypointKind::Approach,
                                                 WaypointKind::Lift, WaypointKind::Transfer}));
  EXPECT_EQ(p.stats.straight_motions, 2);
  EXPECT_EQ(p.stats.planned_motions, 0);
  EXPECT_EQ(p.stats.validator_rejections, 0);
  EXPECT_TRUE(p.waypoints.front().pose.isApprox(f.settings.home));
  EXPECT_TRUE(p.waypoints.back().pose.isApprox(f.settings.drop_off));
  // The pre-grasp lies approach_clearance above the grasp; the lift ends at lift_height.
  EXPECT_NEAR(p.waypoints[1].pose.translation().z(), 0.04 + f.gripper.approach_clearance, 1e-9);
  EXPECT_NEAR(p.waypoints[3].pose.translation().z(), f.settings.lift_height, 1e-9);
  EXPECT_FALSE(p.waypoints[2].holding);
  EXPECT_TRUE(p.waypoints[3].holding);
  EXPECT_NEAR(p.waypoints[3].opening, 0.03, 1e-9);  // closed on the object's width
  for (std::size_t k = 1; k < p.waypoints.size(); ++k) EXPECT_GT(p.waypoints[k].time, p.waypoints[k - 1].time);
}

TEST(MotionPlanner, ALidOverTheTargetHasNoPathAndSaysWhy) {
  Query f;
  const int box = f.world.object({-0.015, -0.03, 0}, {0.015, 0.03, 0.06});
  f.world.object({-0.08, -0.08, 0.075}, {0.08, 0.08, 0.085}, "lid");  // covers the column
  const Path p = f.plan(graspOf(f.world, box));
  EXPECT_FALSE(p.found);
  // A pre-grasp above the lid is free; the way down from it is not.
  EXPECT_EQ(p.reason.rfind("the approach column is blocked: the fingers meet", 0), 0u) << p.reason;
  EXPECT_NE(p.reason.find("segment 1 lid"), std::string::npos) << p.reason;
  EXPECT_TRUE(p.waypoints.empty());
}

TEST(MotionPlanner, APreGraspBesideATallNeighbourBacksOffAlongTheToolAxis) {
  Query f;
  const int box = f.world.object({-0.015, -0.03, 0}, {0.015, 0.03, 0.06});
  // Beside the palm, 4 mm from it, up to just above where the palm is at the nearest
  // pre-grasp: inside the free motions' padding there, outside the approach's.
  f.world.object({0.044, -0.05, 0}, {0.09, 0.05, 0.142}, "tower");
  const Path p = f.plan(graspOf(f.world, box));
  ASSERT_TRUE(p.found) << p.reason;
  ASSERT_EQ(kinds(p), (std::vector<WaypointKind>{WaypointKind::Start, WaypointKind::Free, WaypointKind::Approach,
                                                 WaypointKind::Lift, WaypointKind::Transfer}));
  EXPECT_NEAR(p.waypoints[1].pose.translation().z(), 0.04 + 2 * f.gripper.approach_clearance, 1e-9);
  EXPECT_EQ(p.stats.validator_rejections, 0);
}

TEST(MotionPlanner, ABarOverTheTargetBlocksTheApproachColumn) {
  Query f;
  const int box = f.world.object({-0.015, -0.03, 0}, {0.015, 0.03, 0.06});
  f.world.object({-0.1, -0.01, 0.075}, {0.1, 0.01, 0.08}, "bar");  // under the pre-grasp, over the grasp
  const Path p = f.plan(graspOf(f.world, box));
  EXPECT_FALSE(p.found);
  EXPECT_EQ(p.reason.rfind("the approach column is blocked: the fingers meet", 0), 0u) << p.reason;
  EXPECT_NE(p.reason.find("segment 1 bar"), std::string::npos) << p.reason;
}

// Neighbours as tall as the target on both sides along the closing axis, `gap` from it.
Path graspBetweenNeighbours(double gap) {
  Query f;
  const int box = f.world.object({-0.015, -0.03, 0}, {0.015, 0.03, 0.06});
  f.world.object({0.015 + gap, -0.05, 0}, {0.015 + gap + 0.04, 0.05, 0.06}, "right");
  f.world.object({-0.055 - gap, -0.05, 0}, {-0.015 - gap, 0.05, 0.06}, "left");
  return f.plan(graspOf(f.world, box));
}

TEST(MotionPlanner, FingersPassThroughAGapTheyFitAndNotThroughANarrowerOne) {
  // Each finger is 10 mm thick, its pad 5 mm from the target: it needs 15 mm.
  const Path fits = graspBetweenNeighbours(0.025);
  EXPECT_TRUE(fits.found) << fits.reason;
  const Path tight = graspBetweenNeighbours(0.010);
  EXPECT_FALSE(tight.found);
  EXPECT_EQ(tight.reason.rfind("the approach column is blocked", 0), 0u) << tight.reason;
}

TEST(MotionPlanner, TheTargetsOwnVoxelsBlockOnlyUntilTheApproach) {
  // A cap over the stem, both the target's: the fingers may pass its voxels on the way in.
  Query own;
  const int target = own.world.object({-0.015, -0.03, 0}, {0.015, 0.03, 0.05}, "stem");
  own.world.solids.push_back({{-0.04, -0.04, 0.05}, {0.04, 0.04, 0.055}, target});
  own.world.segments[target].top.z() = 0.055;
  const Action grasp = graspOf(own.world, target, 0.035);
  const Path p = own.plan(grasp);
  EXPECT_TRUE(p.found) << p.reason;

  // The same cap as another segment's blocks the same approach.
  Query other;
  const int t2 = other.world.object({-0.015, -0.03, 0}, {0.015, 0.03, 0.05}, "stem");
  other.world.object({-0.04, -0.04, 0.05}, {0.04, 0.04, 0.055}, "cap");
  other.world.segments[t2].top.z() = 0.055;
  const Path q = other.plan(graspOf(other.world, t2, 0.035));
  EXPECT_FALSE(q.found);
  EXPECT_NE(q.reason.find("segment 1 cap"), std::string::npos) << q.reason;

  // Before the approach they count: a pre-grasp inside the target is refused, and so is one
  // farther back whose way down meets the target.
  Query deep;
  const int t3 = deep.world.object({-0.015, -0.03, 0}, {0.015, 0.03, 0.12}, "tall");
  deep.world.solids.push_back({{-0.035, -0.035, 0.10}, {0.035, 0.035, 0.12}, t3});  // a wide head of its own
  const Path r = deep.plan(graspOf(deep.world, t3, 0.09));
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.reason.rfind("no collision-free pre-grasp", 0), 0u) << r.reason;
  EXPECT_NE(r.reason.find("segment 0 tall"), std::string::npos) << r.reason;
}

TEST(MotionPlanner, AnObjectOverTheTargetsEndStopsTheLiftThoughTheFingersPass) {
  Query f;
  const int box = f.world.object({-0.015, -0.06, 0}, {0.015, 0.06, 0.06});  // long along y
  f.world.object({-0.05, 0.03, 0.08}, {0.05, 0.08, 0.09}, "plank");        // over its +y end, beside the jaws
  const Path p = f.plan(graspOf(f.world, box));
  EXPECT_FALSE(p.found);
  EXPECT_EQ(p.reason.rfind("the lift is blocked: going up the object meets segment 1 plank", 0), 0u) << p.reason;
}

// A post between the bin and the drop-off, `top` high, across the whole workspace.
std::vector<pilepick::Fixture> withPost(double top) {
  std::vector<pilepick::Fixture> fixtures = binFixtures(Bin{});
  pilepick::Fixture post{"post", {}};
  post.box.center = Eigen::Vector3d(0.27, 0, 0.5 * top);
  post.box.size = Eigen::Vector3d(0.02, 1.0, top);
  fixtures.push_back(post);
  return fixtures;
}

TEST(MotionPlanner, TheHeldObjectIsCarriedAroundWhatStandsInTheWay) {
  Query f;
  const int box = f.world.object({-0.015, -0.03, 0}, {0.015, 0.03, 0.10});
  f.scene.fixtures = withPost(0.40);
  const Path p = f.plan(graspOf(f.world, box));
  ASSERT_TRUE(p.found) << p.reason;
  EXPECT_GE(p.stats.planned_motions, 1);  // the straight transfer would hit the post
  // Somewhere on the transfer the held object's bottom (8 cm under the tool) clears the post.
  double highest = 0;
  for (const Waypoint& w : p.waypoints)
    if (w.kind == WaypointKind::Transfer) highest = std::max(highest, w.pose.translation().z());
  EXPECT_GT(highest, 0.40 + 0.08);
}

TEST(MotionPlanner, AnUnreachableDropOffGivesUpAtTheTimeLimitAndSaysSo) {
  // How long that takes is the planning benchmark's business; here only that it gives up
  // on the time limit, naming it, after the sampling planner tried.
  Query f;
  const int box = f.world.object({-0.015, -0.03, 0}, {0.015, 0.03, 0.06});
  f.scene.fixtures = withPost(kWorkspaceMax.z() + 0.1);
  f.settings.time_limit = 0.25;
  const Path p = f.plan(graspOf(f.world, box));
  EXPECT_FALSE(p.found);
  EXPECT_EQ(p.reason.rfind("no path from the lift to the drop-off: the time limit was reached (0.25 s)", 0), 0u) << p.reason;
  EXPECT_GT(p.stats.collision_checks, 0);
}

// A tower between home and the target, on the far side of the camera's axis from the
// target so that it hides none of it: the straight line to the pre-grasp runs into it.
void addTower(Query& f) {
  f.world.clutter({-0.04, -0.12, 0}, {0.0, 0.12, 0.24});
  f.settings.home.translation() = Eigen::Vector3d(-0.15, 0, 0.30);
}

Path aroundTheTower(std::uint32_t seed) {
  Query f;
  const int box = f.world.object({0.105, -0.03, 0}, {0.135, 0.03, 0.06});
  addTower(f);
  f.settings.seed = seed;
  return f.plan(graspOf(f.world, box, 0.02, M_PI / 2));  // jaws along y: the palm stays clear of the tower
}

TEST(MotionPlanner, TheSameSeedGivesTheSamePath) {
  const Path a = aroundTheTower(7), b = aroundTheTower(7);
  ASSERT_TRUE(a.found) << a.reason;
  EXPECT_GE(a.stats.planned_motions, 1);
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (std::size_t k = 0; k < a.waypoints.size(); ++k) EXPECT_EQ(a.waypoints[k].configuration, b.waypoints[k].configuration);
}

TEST(MotionPlanner, ASweepTowardsAWallStopsShortOfIt) {
  Query f;
  f.world.object({-0.05, -0.05, 0}, {0.05, 0.05, 0.04});
  Action a;
  a.kind = ActionKind::Sweep;
  a.sweep.start = Eigen::Vector3d(-0.1, 0.08, 0.02);
  a.sweep.end = Eigen::Vector3d(0.3, 0.08, 0.02);  // 10 cm past the +x wall
  a.sweep.direction = Eigen::Vector3d::UnitX();
  a.sweep.height = 0.02;
  const Path p = f.plan(a);
  ASSERT_TRUE(p.found) << p.reason;
  EXPECT_EQ(kinds(p), (std::vector<WaypointKind>{WaypointKind::Start, WaypointKind::Free, WaypointKind::Approach,
                                                 WaypointKind::Sweep, WaypointKind::Lift}));
  const double end_x = p.waypoints[3].pose.translation().x();
  const double front = 0.5 * f.gripper.palm_depth;  // the palm leads, tool y along the sweep
  EXPECT_LE(end_x + front, 0.20);
  EXPECT_GE(end_x + front, 0.19);
  ASSERT_EQ(p.notes.size(), 1u);
  EXPECT_NE(p.notes[0].find("bin wall +x"), std::string::npos) << p.notes[0];
}

TEST(MotionPlanner, APathTheCoarseCheckMissesIsRefusedAndCounted) {
  // Checked only at its ends, the straight line from home steps over a 5 mm shelf; the
  // validator does not.
  Query f;
  const int box = f.world.object({-0.015, -0.03, 0}, {0.015, 0.03, 0.06});
  f.scene.fixtures = binFixtures(Bin{});
  pilepick::Fixture shelf{"shelf", {}};
  shelf.box.center = Eigen::Vector3d(0, 0, 0.38);  // between home's gripper and the lifted one
  shelf.box.size = Eigen::Vector3d(0.3, 0.3, 0.005);
  f.scene.fixtures.push_back(shelf);
  f.settings.check_resolution = 0.5;
  f.settings.time_limit = 0.2;
  const Path p = f.plan(graspOf(f.world, box));
  EXPECT_FALSE(p.found);
  EXPECT_GE(p.stats.validator_rejections, 1);
  EXPECT_NE(p.reason.find("the independent check refused the planned path"), std::string::npos) << p.reason;
  EXPECT_NE(p.reason.find("shelf"), std::string::npos) << p.reason;
}

TEST(MotionPlanner, SettingsItCannotUseAreRefused) {
  const GripperModel g;
  const FreeGripper robot(g, kWorkspaceMin, kWorkspaceMax);
  PlannerSettings s;
  s.planner = "RRTConect";
  EXPECT_THROW(MotionPlanner(robot, g, s), std::invalid_argument);
  s = {};
  s.padding = -0.001;
  EXPECT_THROW(MotionPlanner(robot, g, s), std::invalid_argument);
  s = {};
  s.time_limit = -1;
  EXPECT_THROW(MotionPlanner(robot, g, s), std::invalid_argument);
  for (const char* name : {"RRTConnect", "PRM", "KPIECE1", "BiTRRT"}) {
    s = {};
    s.planner = name;
    EXPECT_NO_THROW(MotionPlanner(robot, g, s)) << name;
  }
}

TEST(MotionPlanner, OtherPlannersSolveTheDetourToo) {
  for (const char* name : {"PRM", "KPIECE1", "RRT", "LazyPRM"}) {
    Query f;
    const int box = f.world.object({0.105, -0.03, 0}, {0.135, 0.03, 0.06});
    addTower(f);
    f.settings.planner = name;
    f.settings.time_limit = 2;
    const Path p = f.plan(graspOf(f.world, box, 0.02, M_PI / 2));
    EXPECT_TRUE(p.found) << name << ": " << p.reason;
  }
}

}  // namespace
}  // namespace pilepick
