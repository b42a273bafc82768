// The gripper moving through a simulated pile: what it grasps goes with it and out, what
// it does not touch stays, what rests on a lifted object comes down again.
#include <gtest/gtest.h>

#include "pilepick/physics/pile_simulator.h"
#include "pilepick/scene/catalog.h"
#include "catalog_objects.h"

using namespace pilepick;

namespace {

const Catalog& catalog() { return pilepick::testing::projectCatalog(); }

SceneObject at(const std::string& name, const Eigen::Vector3d& p,
               const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  return pilepick::testing::objectAt(name, p, q);
}

// Pointing down (tool z = world -z), jaws closing along world x.
Eigen::Isometry3d down(const Eigen::Vector3d& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  t.translation() = p;
  return t;
}

Waypoint wp(WaypointKind kind, double time, const Eigen::Vector3d& p, double opening, bool holding) {
  Waypoint w;
  w.kind = kind;
  w.time = time;
  w.pose = down(p);
  w.opening = opening;
  w.holding = holding;
  return w;
}

// A top-down grasp of what stands at (x, y) with its top at `top`: down to 3 cm below the
// top, close, lift 25 cm, carry 40 cm along +x (over the wall, outside the bin).
Path grasp(double x, double y, double top, double open, double closed) {
  Path p;
  p.found = true;
  p.action = ActionKind::Grasp;
  p.waypoints = {wp(WaypointKind::Start, 0, {x, y, top + 0.15}, open, false),
                 wp(WaypointKind::Approach, 2.4, {x, y, top - 0.03}, open, false),
                 wp(WaypointKind::Lift, 7.4, {x, y, top + 0.22}, closed, true),
                 wp(WaypointKind::Transfer, 9.4, {x + 0.40, y, top + 0.22}, closed, true)};
  return p;
}

// A sweep with closed jaws along +x at tool height z, from x0 to x1, then straight up.
Path sweep(double x0, double x1, double z) {
  Path p;
  p.found = true;
  p.action = ActionKind::Sweep;
  p.waypoints = {wp(WaypointKind::Start, 0, {x0, 0.0, 0.25}, 0.0, false),
                 wp(WaypointKind::Approach, 2.0, {x0, 0.0, z}, 0.0, false),
                 wp(WaypointKind::Sweep, 2.0 + (x1 - x0) / 0.05, {x1, 0.0, z}, 0.0, false),
                 wp(WaypointKind::Lift, 6.0 + (x1 - x0) / 0.05, {x1, 0.0, 0.25}, 0.0, false)};
  return p;
}

// A drag: the closed fingertips come down on (x, y0) to z, move along y to y1, go up.
Path drag(double x, double y0, double y1, double z) {
  Path p;
  p.found = true;
  p.action = ActionKind::Sweep;
  p.drag = true;
  const double length = std::abs(y1 - y0);
  p.waypoints = {wp(WaypointKind::Start, 0, {x, y0, 0.25}, 0.0, false),
                 wp(WaypointKind::Approach, 4.0, {x, y0, z}, 0.0, false),
                 wp(WaypointKind::Sweep, 4.0 + length / 0.05, {x, y1, z}, 0.0, false),
                 wp(WaypointKind::Lift, 8.0 + length / 0.05, {x, y1, 0.25}, 0.0, false)};
  return p;
}

// One object laid 1 mm from the +y wall, settled, then dragged off it along -y: the
// fingertips come down 1 cm wallward of its centre, 5 mm below its `top`, and go `length`.
struct Dragged {
  Eigen::Vector3d before, after;
  ExecutionReport report;
};
Dragged dragOffTheWall(const std::string& name, double half_width, double centre_height, double top, double length,
                       const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  PileSimulator sim(Bin{}, catalog());
  sim.add(at(name, {0.0, 0.15 - half_width - 0.001, centre_height}, q));
  sim.settle();
  Dragged d;
  d.before = sim.objects()[0].pose.translation();
  d.report = sim.execute(drag(0.0, d.before.y() + 0.01, d.before.y() + 0.01 - length, top - 0.005), GripperModel{}, -1);
  d.after = sim.objects()[0].pose.translation();
  return d;
}

const Eigen::Quaterniond kOnItsSide(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));

TEST(PathExecution, ADragRollsACanOffTheWallItLiesAgainst) {
  // A soda can lying along the +y wall: no finger fits on the wall side.
  const double r = 0.033;
  const Dragged d = dragOffTheWall("soda_can", r, r, 2 * r, 0.04, kOnItsSide);
  EXPECT_FALSE(d.report.push_stopped) << d.report.peak_push_force << " N";
  EXPECT_LT(d.report.peak_push_force, GripperModel{}.max_push_force);
  EXPECT_LT(d.after.y(), d.before.y() - 0.02) << "a finger's room and more between the can and the wall";
  EXPECT_NEAR(d.after.z(), r, 0.003) << "still lying on the floor";
}

TEST(PathExecution, ADragSlidesAnUprightBoxAlongTheFloor) {
  // An upright mint box (its 95 mm along z) against the +y wall, dragged 8 cm by its top.
  const Dragged d = dragOffTheWall("mint_box", 0.0305, 0.0475, 0.095, 0.08, kOnItsSide);
  EXPECT_FALSE(d.report.push_stopped) << d.report.peak_push_force << " N";
  EXPECT_LT(d.after.y(), d.before.y() - 0.02);
  EXPECT_NEAR(d.after.z(), d.before.z(), 0.005) << "still upright";
}

TEST(PathExecution, ADragSlidesAFlatBoxOffTheWall) {
  // A mint box lying flat, dragged 4 cm by its top: it slides about half as far as the
  // fingertips go, which leaves a finger's room between it and the wall.
  const Dragged d = dragOffTheWall("mint_box", 0.0305, 0.0105, 0.021, 0.04);
  EXPECT_FALSE(d.report.push_stopped) << d.report.peak_push_force << " N";
  EXPECT_LT(d.after.y(), d.before.y() - 0.015);
  EXPECT_NEAR(d.after.z(), d.before.z(), 0.003) << "still lying flat";
}

TEST(PathExecution, ASweepPushesWhatItMeets) {
  PileSimulator sim(Bin{}, catalog());
  sim.add(at("tuna_can", {-0.02, 0.0, 0.0175}));
  sim.settle();
  const ExecutionReport r = sim.execute(sweep(-0.12, 0.06, 0.01), GripperModel{}, -1);
  EXPECT_FALSE(r.push_stopped) << r.peak_push_force << " N";
  EXPECT_GT(r.peak_push_force, 0.0);
  ASSERT_EQ(sim.size(), 1u);
  EXPECT_GT(sim.objects()[0].pose.translation().x(), 0.02);
  EXPECT_LT(sim.objects()[0].pose.translation().z(), 0.03);
}

TEST(PathExecution, ASweepStopsWhereThePilePushesBackTooHard) {
  // The line runs into the wall with the can caught in front of the tool.
  const auto run = [](double limit, ExecutionReport& r) -> Eigen::Vector3d {
    PileSimulator sim(Bin{}, catalog());
    sim.add(at("tuna_can", {0.10, 0.0, 0.0175}));
    sim.settle();
    GripperModel gripper;
    gripper.max_push_force = limit;
    r = sim.execute(sweep(0.0, 0.19, 0.01), gripper, -1);
    return sim.objects()[0].pose.translation();
  };
  ExecutionReport free, guarded;
  const Eigen::Vector3d pushed = run(1e9, free);
  EXPECT_FALSE(free.push_stopped);
  const double limit = 0.5 * free.peak_push_force;  // the wall pushes back this hard at some point
  const Eigen::Vector3d stopped = run(limit, guarded);
  EXPECT_TRUE(guarded.push_stopped);
  EXPECT_LE(guarded.peak_push_force, free.peak_push_force);
  EXPECT_GT(guarded.peak_push_force, limit);
  // Stopped short, the tool moved the can less far, and lifted away without carrying it.
  EXPECT_LT((stopped - Eigen::Vector3d(0.10, 0.0, 0.0175)).norm(), (pushed - Eigen::Vector3d(0.10, 0.0, 0.0175)).norm());
  EXPECT_LT(stopped.z(), 0.03);
  EXPECT_LT(stopped.x(), 0.2);
}

TEST(PathExecution, ASweepThatComesDownOnAnObjectStopsOnTheWayDownAndGoesOnThere) {
  // The sweep starts right above a lying can: the way down would press it into the floor.
  PileSimulator sim(Bin{}, catalog());
  sim.add(at("tuna_can", {0.0, 0.0, 0.0175}));
  sim.settle();
  GripperModel gripper;
  gripper.max_push_force = 60;
  const ExecutionReport r = sim.execute(sweep(0.0, 0.05, 0.005), gripper, -1);
  EXPECT_TRUE(r.push_stopped) << r.peak_push_force << " N";
  EXPECT_GT(r.peak_push_force, 60);
  // Stopped on the can, the tool swept on at that height: the can still lies on the floor,
  // moved along the line by no more than the line is long.
  const Eigen::Vector3d p = sim.objects()[0].pose.translation();
  EXPECT_NEAR(p.z(), 0.0175, 0.005);
  EXPECT_GE(p.x(), -0.005);
  EXPECT_LT((p - Eigen::Vector3d(0.0, 0.0, 0.0175)).norm(), 0.06);
}

TEST(PathExecution, TheGraspedObjectGoesWithTheGripperAndOutOfThePile) {
  PileSimulator sim(Bin{}, catalog());
  sim.add(at("chips_can", {-0.08, 0.0, 0.115}));  // standing: 7.5 cm across, 23 cm high
  sim.add(at("tuna_can", {0.10, 0.05, 0.0175}));
  sim.settle();
  const std::vector<SceneObject> before = sim.objects();
  const ExecutionReport r = sim.execute(grasp(-0.08, 0.0, 0.23, 0.078, 0.070), GripperModel{}, 0);
  EXPECT_TRUE(r.attached);
  ASSERT_TRUE(r.removed.has_value());
  EXPECT_EQ(r.removed->class_name, "chips_can");
  // Released where the path ends: 40 cm along x, lifted.
  EXPECT_NEAR(r.removed->pose.translation().x(), 0.32, 0.01);
  EXPECT_GT(r.removed->pose.translation().z(), 0.3);
  ASSERT_EQ(sim.size(), 1u);
  // The tuna can, far from the gripper's way, has not moved (a few mm of settling aside).
  EXPECT_LT((sim.objects()[0].pose.translation() - before[1].pose.translation()).norm(), 0.003);
  EXPECT_GT(r.simulated_time, 9.0);
}

TEST(PathExecution, AGraspThatDoesNotHoldLiftsNothing) {
  PileSimulator sim(Bin{}, catalog());
  sim.add(at("tuna_can", {0.0, 0.0, 0.0175}));
  sim.settle();
  const ExecutionReport r = sim.execute(grasp(0.0, 0.0, 0.035, 0.095, 0.095), GripperModel{}, -1);
  EXPECT_FALSE(r.attached);
  EXPECT_FALSE(r.removed.has_value());
  ASSERT_EQ(sim.size(), 1u);
  EXPECT_LT(sim.objects()[0].pose.translation().z(), 0.03);  // still on the floor
}

TEST(PathExecution, WhatRestsOnTheLiftedObjectFallsBackIntoTheBin) {
  PileSimulator sim(Bin{}, catalog());
  // Two cereal boxes lying flat side by side (18 cm along x, 5 cm high), a mint box lying
  // across the gap between them. The left box is taken from above, away from the mint box,
  // and lifted: the mint box, half on it, tips and slides off into the bin instead of riding
  // out with it.
  const Eigen::Quaterniond flat(0.5, 0.5, 0.5, 0.5);
  sim.add(at("cereal_box", {-0.095, 0.0, 0.025}, flat));
  sim.add(at("cereal_box", {0.095, 0.0, 0.025}, flat));
  sim.add(at("mint_box", {0.0, 0.0, 0.0615}));
  sim.settle();
  const std::vector<SceneObject> before = sim.objects();
  ASSERT_GT(before[2].pose.translation().z(), 0.055);  // it rests on the boxes
  Path lift = grasp(-0.15, 0.0, 0.05, 0.06, 0.06);
  lift.waypoints[1].pose.translation().z() = 0.052;  // fingertips just above the box: no squeeze
  const ExecutionReport r = sim.execute(lift, GripperModel{}, 0);
  ASSERT_TRUE(r.removed.has_value());
  ASSERT_EQ(sim.size(), 2u);
  const Eigen::Vector3d mint = sim.objects()[1].pose.translation();
  EXPECT_LT(std::abs(mint.x()), 0.5 * Bin{}.inner_size.x());
  EXPECT_LT(std::abs(mint.y()), 0.5 * Bin{}.inner_size.y());
  EXPECT_GT(mint.z(), -0.005);
  EXPECT_LT(mint.z(), 0.1);  // back down, not carried
}

TEST(PathExecution, BadPathsAreRefused) {
  PileSimulator sim(Bin{}, catalog());
  sim.add(at("tuna_can", {0.0, 0.0, 0.0175}));
  Path one;
  one.waypoints = {wp(WaypointKind::Start, 0, {0, 0, 0.3}, 0.05, false)};
  EXPECT_THROW(sim.execute(one, GripperModel{}, -1), std::invalid_argument);
  Path back = grasp(0, 0, 0.035, 0.05, 0.04);
  back.waypoints[2].time = 1.0;
  EXPECT_THROW(sim.execute(back, GripperModel{}, -1), std::invalid_argument);
  EXPECT_THROW(sim.execute(grasp(0, 0, 0.035, 0.05, 0.04), GripperModel{}, 3), std::out_of_range);
}

}  // namespace
