#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "pilepick/decision/shape_heights.h"
#include "pilepick/scene/shapes.h"

using namespace pilepick;

TEST(ShapeHeights, PointsAreAboveBelowOrBesideTheShape) {
  // A 10 x 4 x 3 cm slab from z = 0 to 0.03, turned 90 degrees: 4 cm along x, 10 along y.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0, 0, 0.015);
  const ShapeHeights h = shapeHeights(transformed(shapes::box(0.10, 0.04, 0.03), pose));
  ASSERT_FALSE(h.empty());
  EXPECT_NEAR(h.nx * h.cell, 0.04, 2 * h.cell);
  EXPECT_NEAR(h.ny * h.cell, 0.10, 2 * h.cell);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Eigen::Vector3f> points = {
      {0.0f, 0.04f, 0.05f},   // above
      {0.01f, -0.04f, 0.06f}, // above
      {0.0f, 0.0f, -0.01f},   // below
      {0.0f, 0.0f, 0.032f},   // on the top, within the margin
      {0.04f, 0.0f, 0.05f},   // beside: outside the footprint along x
      {0.0f, 0.08f, 0.05f},   // beside along y
      {nan, 0.0f, 0.05f}};
  const PointsAgainstShape a = pointsAgainst(h, points, 0.004);
  EXPECT_EQ(a.over_footprint, 4);
  EXPECT_EQ(a.above, 2);
  EXPECT_EQ(a.below, 1);
}

TEST(ShapeHeights, AnEmptyShapeHasNoFootprint) {
  const ShapeHeights h = shapeHeights(TriangleMesh{});
  EXPECT_TRUE(h.empty());
  const PointsAgainstShape a = pointsAgainst(h, {{0, 0, 0}}, 0.004);
  EXPECT_EQ(a.over_footprint + a.above + a.below, 0);
  EXPECT_THROW(shapeHeights(shapes::box(0.1, 0.1, 0.1), 0), std::invalid_argument);
}

TEST(ShapeHeights, AShapeOnAnotherRisesAboveItAndOneBesideItComesNearAtItsHeight) {
  auto slab = [](double x, double y, double z, double sx, double sy, double sz) {
    return shapeHeights(transformed(shapes::box(sx, sy, sz), Eigen::Isometry3d(Eigen::Translation3d(x, y, z + sz / 2))));
  };
  // A 10 x 10 x 3 cm slab on the floor.
  const ShapeHeights lower = slab(0, 0, 0, 0.10, 0.10, 0.03);
  // A 4 cm cube on it: over 4 x 4 cm of its footprint, above its top.
  const ShapeOverShape on = shapeOverShape(slab(0, 0, 0.03, 0.04, 0.04, 0.04), lower, 0.002, 0.01, 0.04);
  EXPECT_GT(on.upper_cells, 80);
  EXPECT_GT(on.above, 0.8 * on.upper_cells);
  EXPECT_EQ(on.nearest, 0.0);
  // The slab is not above the cube: the cube's top is higher wherever both reach.
  const ShapeOverShape under = shapeOverShape(lower, slab(0, 0, 0.03, 0.04, 0.04, 0.04), 0.002, 0.01, 0.04);
  EXPECT_EQ(under.above, 0);
  EXPECT_EQ(under.nearest, 0.04);
  // The cube fitted 1.2 cm off the slab's edge, at the slab's top height: near, but not over.
  const ShapeOverShape off = shapeOverShape(slab(0.082, 0, 0.03, 0.04, 0.04, 0.04), lower, 0.002, 0.01, 0.04);
  EXPECT_EQ(off.above, 0);
  EXPECT_GT(off.nearest, 0.006);
  EXPECT_LT(off.nearest, 0.02);
  // The same cube standing on the floor beside the slab is taller, but not up at its height.
  const ShapeOverShape beside = shapeOverShape(slab(0.082, 0, 0, 0.04, 0.04, 0.07), lower, 0.002, 0.01, 0.04);
  EXPECT_EQ(beside.above, 0);
  EXPECT_EQ(beside.nearest, 0.04);
  // Grids of other cells are not compared.
  EXPECT_THROW(shapeOverShape(shapeHeights(shapes::box(0.1, 0.1, 0.1), 0.002), lower, 0.002, 0.01, 0.04),
               std::invalid_argument);
  EXPECT_EQ(shapeOverShape(ShapeHeights{}, lower, 0.002, 0.01, 0.04).nearest, 0.04);
}
