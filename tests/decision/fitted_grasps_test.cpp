#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "pile_builder.h"
#include "pilepick/decision/fitted_grasps.h"
#include "pilepick/decision/grasp_estimator.h"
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

// The seen points of a 50 mm wide box also hold a neighbour's, 130 x 100 mm in all: no
// jaws span them. Its fitted shape is the box, and across it the jaws close.
TEST(FittedGrasps, APickTooWideOnItsPointsIsGraspedOnItsFittedShape) {
  const Segments segs{pilepick::testing::boxSegment(1, "box", {0, 0}, 0.13, 0.10, 0, 0.05)};
  const GraspEstimator estimator;
  const std::vector<GraspCandidate> on_points = estimator.estimate(segs[0], 0, nullptr);
  ASSERT_EQ(bestGrasp(on_points), nullptr);
  ShapeFits fits;
  ShapeFit fit;
  fit.fitted = true;
  fit.residual = 0.003;
  fit.pose.translation() = Vector3d(0, 0, 0.025);
  fit.mesh = transformed(shapes::box(0.10, 0.05, 0.05), fit.pose);
  fits.fits = {fit};
  fits.heights = {shapeHeights(fit.mesh)};

  const std::vector<GraspCandidate> c = graspsOnFittedShape(estimator, segs, 0, fits, FitAcceptance{0.004}, nullptr);
  const GraspCandidate* best = bestGrasp(c);
  ASSERT_NE(best, nullptr) << rejectionSummary(c);
  EXPECT_NEAR(best->width, 0.05, 0.005);  // the height grid's cells are 4 mm
  EXPECT_NEAR(std::abs(best->pose.linear().col(0).y()), 1.0, 1e-6);  // across the narrow side
  EXPECT_EQ(best->segment, 0);
  EXPECT_EQ(best->on_fitted_shapes, "holds");

  // A fit that explains the seen points worse than the limit is not planned on, nor no fit,
  // unless most of them lie on it and fit it within the limit among themselves.
  fits.fits[0].residual = 0.006;
  EXPECT_TRUE(graspsOnFittedShape(estimator, segs, 0, fits, FitAcceptance{0.004}, nullptr).empty());
  fits.fits[0].inlier_share = FitAcceptance{}.min_inlier_share + 0.05;
  fits.fits[0].inlier_residual = 0.002;
  const std::vector<GraspCandidate> on_most = graspsOnFittedShape(estimator, segs, 0, fits, FitAcceptance{0.004}, nullptr);
  EXPECT_NE(bestGrasp(on_most), nullptr);
  fits.fits[0].inlier_share = FitAcceptance{}.min_inlier_share - 0.05;
  EXPECT_TRUE(graspsOnFittedShape(estimator, segs, 0, fits, FitAcceptance{0.004}, nullptr).empty());
  fits.fits[0].inlier_share = 1;
  fits.fits[0].inlier_residual = 0.005;
  EXPECT_TRUE(graspsOnFittedShape(estimator, segs, 0, fits, FitAcceptance{0.004}, nullptr).empty());
  fits.fits[0].residual = 0.003;
  EXPECT_TRUE(graspsOnFittedShape(estimator, segs, 0, fits, FitAcceptance{0.002}, nullptr).empty());
  fits.fits[0].fitted = false;
  EXPECT_TRUE(graspsOnFittedShape(estimator, segs, 0, fits, FitAcceptance{0.004}, nullptr).empty());
  EXPECT_THROW(graspsOnFittedShape(estimator, segs, 1, fits, FitAcceptance{0.004}, nullptr), std::out_of_range);
}

// The evidence says why a pick was not planned on its fitted shape, with the figures that
// refused it against the ones it needed.
TEST(FittedGrasps, ARefusedFitSaysWhy) {
  ShapeFit fit;
  EXPECT_EQ(fitRefusal(fit, FitAcceptance{}), "it has none");
  fit.fitted = true;
  fit.residual = 0.0062;
  fit.inlier_share = 0.61;
  fit.inlier_residual = 0.0031;
  EXPECT_EQ(fitRefusal(fit, FitAcceptance{}),
            "the fit misses its seen points (RMS 6.2 mm, 61 % of them on the shape at 3.1 mm; it needs 4.0 mm, or 75 % at 4.0 mm)");
  fit.inlier_share = 0.8;
  EXPECT_EQ(fitRefusal(fit, FitAcceptance{}), "its shape shows no top from above");
}
