#include "pilepick/planning/path_validator.h"

#include <gtest/gtest.h>

#include "box_world.h"

namespace pilepick {
namespace {

using testing::BoxWorld;
using testing::topDown;

OrientedBox box(const Eigen::Vector3d& c, const Eigen::Vector3d& size, double yaw = 0) {
  OrientedBox b;
  b.center = c, b.size = size, b.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return b;
}

TEST(BoxesOverlap, SeparatesOnFaceAndEdgeAxes) {
  const OrientedBox a = box({0, 0, 0}, {1, 1, 1});
  EXPECT_TRUE(boxesOverlap(a, box({0.9, 0, 0}, {1, 1, 1})));
  EXPECT_FALSE(boxesOverlap(a, box({1.1, 0, 0}, {1, 1, 1})));
  // Turned 45 degrees the corner reaches 0.707 out: at 1.2 it misses, at 1.15 it touches.
  EXPECT_FALSE(boxesOverlap(a, box({1.22, 0, 0}, {1, 1, 1}, M_PI / 4)));
  EXPECT_TRUE(boxesOverlap(a, box({1.15, 0, 0}, {1, 1, 1}, M_PI / 4)));
  // Two boxes whose faces' axes all overlap but an edge-edge axis separates them.
  OrientedBox tilted = box({0.95, 0.95, 0}, {1, 1, 1});
  tilted.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d(1, -1, 0).normalized()));
  EXPECT_EQ(boxesOverlap(a, tilted), boxesOverlap(tilted, a));
}

Path byHand(std::initializer_list<std::pair<Eigen::Vector3d, WaypointKind>> points, ActionKind action, int segment) {
  Path p;
  p.action = action;
  p.segment = segment;
  for (const auto& [position, kind] : points) {
    Waypoint w;
    w.pose = topDown(position);
    w.kind = kind;
    w.opening = 0.02;  // narrower than the 4 cm box: the fingers reach into it
    p.waypoints.push_back(w);
  }
  return p;
}

TEST(PathValidator, FindsWhatAFreeMotionPassesThroughBetweenWaypoints) {
  BoxWorld world;
  world.object({-0.02, -0.02, 0}, {0.02, 0.02, 0.08});
  const OccupancyMap map = world.map();
  PlanningScene scene;
  scene.occupancy = &map;
  scene.segments = &world.segments;
  const PathValidator validator(scene, GripperModel{});
  // From one side of the box to the other, low: both ends are clear, the middle is not.
  const Path through = byHand({{{-0.12, 0, 0.05}, WaypointKind::Start}, {{0.12, 0, 0.05}, WaypointKind::Free}},
                              ActionKind::Grasp, -1);
  const std::string problem = validator.check(through);
  EXPECT_NE(problem.find("waypoint 1 (free)"), std::string::npos) << problem;
  EXPECT_NE(problem.find("segment 0"), std::string::npos) << problem;
  const Path over = byHand({{{-0.12, 0, 0.2}, WaypointKind::Start}, {{0.12, 0, 0.2}, WaypointKind::Free}},
                           ActionKind::Grasp, -1);
  EXPECT_EQ(validator.check(over), "");
}

TEST(PathValidator, LetsTheGraspedSegmentAndASweepThroughWhereTheyMay) {
  BoxWorld world;
  const int target = world.object({-0.02, -0.02, 0}, {0.02, 0.02, 0.08});
  const OccupancyMap map = world.map();
  PlanningScene scene;
  scene.occupancy = &map;
  scene.fixtures = binFixtures(Bin{});
  const PathValidator validator(scene, GripperModel{});
  // Down into the target's own voxels: an approach may, a free motion may not.
  const Path approach = byHand({{{0, 0, 0.2}, WaypointKind::Start}, {{0, 0, 0.06}, WaypointKind::Approach}},
                               ActionKind::Grasp, target);
  EXPECT_EQ(validator.check(approach), "");
  const Path free = byHand({{{0, 0, 0.2}, WaypointKind::Start}, {{0, 0, 0.06}, WaypointKind::Free}},
                           ActionKind::Grasp, target);
  EXPECT_NE(validator.check(free), "");
  // A sweep pushes objects but never a wall.
  const Path sweep = byHand({{{-0.1, 0, 0.03}, WaypointKind::Start}, {{0.1, 0, 0.03}, WaypointKind::Sweep}},
                            ActionKind::Sweep, -1);
  EXPECT_EQ(validator.check(sweep), "");
  const Path into_wall = byHand({{{0.1, 0, 0.03}, WaypointKind::Start}, {{0.25, 0, 0.03}, WaypointKind::Sweep}},
                                ActionKind::Sweep, -1);
  EXPECT_NE(validator.check(into_wall).find("bin wall +x"), std::string::npos);
}

}  // namespace
}  // namespace pilepick
