#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "pilepick/decision/fitted_grasps.h"
#include "pilepick/scene/shapes.h"
#include "top_down_grasp.h"

using namespace pilepick;
using Eigen::Vector3d;

namespace {

// A 5 cm cube on the floor at (x, 0), fitted.
ShapeFit cubeAt(double x) {
  ShapeFit f;
  f.fitted = true;
  f.pose.translation() = Vector3d(x, 0, 0.025);
  f.mesh = transformed(shapes::box(0.05, 0.05, 0.05), f.pose);
  return f;
}

// Feasible top-down grasp closing along world x, fingertips 1 cm above the floor at x.
GraspCandidate feasibleAt(double x, double opening = 0.07) {
  GraspCandidate g = pilepick::testing::topDownGrasp(Vector3d(x, 0, 0.01), opening);
  g.feasible = true;
  return g;
}

}  // namespace

TEST(FittedGrasps, GraspsThatHoldOnTheFittedShapeGoFirst) {
  // Segment 0 is the cube at 0, segment 1 a cube 12 cm away. The seen points put the first
  // grasp between the two, on nothing; the second lands a finger on the hidden part; the
  // third closes on segment 0's shape.
  ShapeFits fits;
  fits.fits = {cubeAt(0), cubeAt(0.12)};
  const GripperModel gripper;
  GraspCandidate rejected = feasibleAt(0);
  rejected.feasible = false;
  rejected.rejection = "too wide for the gripper";
  std::vector<GraspCandidate> c = {feasibleAt(0.06, 0.03), feasibleAt(0.035, 0.07), rejected, feasibleAt(0)};
  preferGraspsThatHoldOnFittedShapes(c, 0, fits, gripper);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_DOUBLE_EQ(c[0].pose.translation().x(), 0.0);
  EXPECT_EQ(c[0].on_fitted_shapes, "holds");
  EXPECT_DOUBLE_EQ(c[1].pose.translation().x(), 0.06);
  EXPECT_NE(c[1].on_fitted_shapes.find("closing: nothing of object 0"), std::string::npos) << c[1].on_fitted_shapes;
  EXPECT_DOUBLE_EQ(c[2].pose.translation().x(), 0.035);
  EXPECT_NE(c[2].on_fitted_shapes.find("collision"), std::string::npos) << c[2].on_fitted_shapes;
  // Rejected candidates stay last and are not tried on the shapes.
  EXPECT_FALSE(c[3].feasible);
  EXPECT_TRUE(c[3].on_fitted_shapes.empty());
}

TEST(FittedGrasps, WithoutAFitNothingMoves) {
  ShapeFits fits;
  fits.fits = {ShapeFit{}, cubeAt(0.12)};
  std::vector<GraspCandidate> c = {feasibleAt(0.3), feasibleAt(0.12)};
  preferGraspsThatHoldOnFittedShapes(c, 0, fits, GripperModel{});
  EXPECT_DOUBLE_EQ(c[0].pose.translation().x(), 0.3);
  EXPECT_TRUE(c[0].on_fitted_shapes.empty());
  EXPECT_THROW(preferGraspsThatHoldOnFittedShapes(c, 2, fits, GripperModel{}), std::out_of_range);
}
