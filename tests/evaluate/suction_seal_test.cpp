// The suction cup on true shapes: a flat face seals, a can's curved side and a face edge do
// not, and a neighbour under the lip or the hand is a collision.
#include <gtest/gtest.h>

#include "pilepick/core/grasp_check.h"
#include "pilepick/scene/shapes.h"
#include "top_down_grasp.h"

using namespace pilepick;
using Eigen::Vector3d;

namespace {

GripperModel withCup() {
  GripperModel g;
  g.suction.diameter = 0.030;
  return g;
}

GraspCandidate suctionAt(const Vector3d& lip) {
  GraspCandidate g = pilepick::testing::topDownGrasp(lip, 0);
  g.tool = Tool::Suction;
  return g;
}

TriangleMesh placed(const TriangleMesh& m, const Vector3d& at, const Eigen::Quaterniond& turn = Eigen::Quaterniond::Identity()) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = turn.toRotationMatrix();
  pose.translation() = at;
  return transformed(m, pose);
}

const std::vector<TriangleMesh> kFloor = {placed(shapes::box(1.0, 1.0, 0.01), {0, 0, -0.005})};

}  // namespace

TEST(SuctionSeal, AFlatFaceSealsWhereverTheLipFirstTouchesIt) {
  const std::vector<TriangleMesh> objects = {placed(shapes::box(0.13, 0.18, 0.05), {0, 0, 0.025})};
  const GraspCheck c = checkGrasp(suctionAt({0.02, 0.03, 0.05}), withCup(), 0, objects, kFloor);
  EXPECT_TRUE(c.valid()) << c.reason;
  EXPECT_GT(c.points_between, 20);
  // Planned 4 mm above the face, the cup still meets it on the way in.
  EXPECT_TRUE(checkGrasp(suctionAt({0.02, 0.03, 0.054}), withCup(), 0, objects, kFloor).valid());
  // 2 cm above, the approach would stop in the air.
  const GraspCheck high = checkGrasp(suctionAt({0.02, 0.03, 0.07}), withCup(), 0, objects, kFloor);
  EXPECT_FALSE(high.closes);
  EXPECT_NE(high.reason.find("sealing: nothing of object 0 under the lip"), std::string::npos) << high.reason;
}

TEST(SuctionSeal, ACansCurvedSideDoesNotSealItsFlatEndDoes) {
  // A soda can lying along x: its side's top line at z = 2 r.
  const double r = 0.033;
  const Eigen::Quaterniond lying(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()));
  const std::vector<TriangleMesh> lying_can = {placed(shapes::cylinder(r, 0.122, 64), {0, 0, r}, lying)};
  const GraspCheck side = checkGrasp(suctionAt({0, 0, 2 * r}), withCup(), 0, lying_can, kFloor);
  EXPECT_FALSE(side.closes);
  EXPECT_NE(side.reason.find("sealing:"), std::string::npos) << side.reason;
  EXPECT_NE(side.reason.find("lip sectors lie more than 1.5 mm off"), std::string::npos) << side.reason;
  // Standing, its top is flat.
  const std::vector<TriangleMesh> standing = {placed(shapes::cylinder(r, 0.122, 64), {0, 0, 0.061})};
  EXPECT_TRUE(checkGrasp(suctionAt({0, 0, 0.122}), withCup(), 0, standing, kFloor).valid());
}

TEST(SuctionSeal, TheLipMustLieWhollyOnTheFace) {
  const std::vector<TriangleMesh> objects = {placed(shapes::box(0.10, 0.10, 0.04), {0, 0, 0.02})};
  // 5 mm in from the edge, a third of the lip hangs over it.
  const GraspCheck c = checkGrasp(suctionAt({0.045, 0, 0.04}), withCup(), 0, objects, kFloor);
  EXPECT_FALSE(c.closes);
  EXPECT_NE(c.reason.find("sealing:"), std::string::npos) << c.reason;
  EXPECT_TRUE(checkGrasp(suctionAt({0.030, 0, 0.04}), withCup(), 0, objects, kFloor).valid());
}

TEST(SuctionSeal, ANeighbourInTheCupsOrTheHandsWayCollides) {
  // A plank resting across the face 1 cm from the lip's centre reaches into the cup.
  const std::vector<TriangleMesh> objects = {placed(shapes::box(0.13, 0.18, 0.05), {0, 0, 0.025}),
                                             placed(shapes::box(0.02, 0.20, 0.01), {0.02, 0, 0.055})};
  const GraspCheck c = checkGrasp(suctionAt({0, 0, 0.05}), withCup(), 0, objects, kFloor);
  EXPECT_TRUE(c.collides);
  EXPECT_EQ(c.colliding_object, 1);
  EXPECT_FALSE(c.valid());
  // Away from it the face seals and nothing is hit.
  EXPECT_TRUE(checkGrasp(suctionAt({-0.04, 0, 0.05}), withCup(), 0, objects, kFloor).valid());
}

TEST(SuctionSeal, AHandWithoutACupHoldsNothingBySuction) {
  const std::vector<TriangleMesh> objects = {placed(shapes::box(0.13, 0.18, 0.05), {0, 0, 0.025})};
  const GraspCheck c = checkGrasp(suctionAt({0, 0, 0.05}), GripperModel{}, 0, objects, kFloor);
  EXPECT_FALSE(c.valid());
  EXPECT_EQ(c.reason, "tool: the hand has no suction cup");
}
