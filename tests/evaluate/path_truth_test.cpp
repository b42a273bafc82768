#include "pilepick/evaluate/path_truth.h"

#include <gtest/gtest.h>

#include "pilepick/scene/shapes.h"

namespace pilepick {
namespace {

// A closed box mesh with corners lo and hi.
TriangleMesh boxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d size = hi - lo;
  return transformed(shapes::box(size.x(), size.y(), size.z()), Eigen::Isometry3d(Eigen::Translation3d(0.5 * (lo + hi))));
}

Waypoint at(const Eigen::Vector3d& p, WaypointKind kind, bool holding = false) {
  Waypoint w;
  w.pose = Eigen::Translation3d(p) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());  // pointing down
  w.kind = kind;
  w.opening = 0.05;
  w.holding = holding;
  return w;
}

TEST(PathTruth, AFreeMotionThroughAnObjectTouchesItAndOneOverItDoesNot) {
  const std::vector<TriangleMesh> objects{boxMesh({-0.02, -0.02, 0}, {0.02, 0.02, 0.08})};
  Path through;
  through.action = ActionKind::Grasp;
  through.waypoints = {at({-0.15, 0, 0.05}, WaypointKind::Start), at({0.15, 0, 0.05}, WaypointKind::Free)};
  const PathTruth t = checkPathOnTruth(through, GripperModel{}, -1, objects, {});
  EXPECT_TRUE(t.touches);
  EXPECT_EQ(t.object, 0);
  EXPECT_EQ(t.waypoint, 1);
  Path over = through;
  over.waypoints = {at({-0.15, 0, 0.2}, WaypointKind::Start), at({0.15, 0, 0.2}, WaypointKind::Free)};
  EXPECT_FALSE(checkPathOnTruth(over, GripperModel{}, -1, objects, {}).touches);
  // The grasped object may be touched.
  EXPECT_FALSE(checkPathOnTruth(through, GripperModel{}, 0, objects, {}).touches);
}

TEST(PathTruth, ASweepMayPushObjectsButNotMeetAWall) {
  const std::vector<TriangleMesh> objects{boxMesh({-0.02, -0.02, 0}, {0.02, 0.02, 0.08})};
  OrientedBox wall;
  wall.center = Eigen::Vector3d(0.205, 0, 0.075);
  wall.size = Eigen::Vector3d(0.01, 0.32, 0.15);
  Path sweep;
  sweep.action = ActionKind::Sweep;
  sweep.waypoints = {at({-0.1, 0, 0.03}, WaypointKind::Start), at({0.1, 0, 0.03}, WaypointKind::Sweep)};
  EXPECT_FALSE(checkPathOnTruth(sweep, GripperModel{}, -1, objects, {wall}).touches);
  sweep.waypoints.back() = at({0.2, 0, 0.03}, WaypointKind::Sweep);
  const PathTruth t = checkPathOnTruth(sweep, GripperModel{}, -1, objects, {wall});
  EXPECT_TRUE(t.touches);
  EXPECT_TRUE(t.fixture);
}

TEST(PathTruth, TheCarriedObjectMayNotMeetAWallOnTheTransfer) {
  // Grasped at its top, carried low towards the wall: the fingers pass over it, the object does not.
  const std::vector<TriangleMesh> objects{boxMesh({-0.02, -0.02, 0}, {0.02, 0.02, 0.08})};
  OrientedBox wall;
  wall.center = Eigen::Vector3d(0.205, 0, 0.05);
  wall.size = Eigen::Vector3d(0.01, 0.32, 0.10);
  Path p;
  p.action = ActionKind::Grasp;
  p.waypoints = {at({0, 0, 0.2}, WaypointKind::Start), at({0, 0, 0.07}, WaypointKind::Approach),
                 at({0, 0, 0.12}, WaypointKind::Lift, true), at({0.25, 0, 0.12}, WaypointKind::Transfer, true)};
  const PathTruth t = checkPathOnTruth(p, GripperModel{}, 0, objects, {wall});
  EXPECT_TRUE(t.touches);
  EXPECT_EQ(t.waypoint, 3);
  p.waypoints.back() = at({0.25, 0, 0.2}, WaypointKind::Transfer, true);
  p.waypoints.insert(p.waypoints.end() - 1, at({0, 0, 0.2}, WaypointKind::Lift, true));
  EXPECT_FALSE(checkPathOnTruth(p, GripperModel{}, 0, objects, {wall}).touches);
}

}  // namespace
}  // namespace pilepick
