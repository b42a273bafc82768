// Where a target nobody sees may hide, and the sweep line through it.
#include <gtest/gtest.h>

#include "pile_builder.h"
#include "pilepick/decision/sweep_estimator.h"

using namespace pilepick;
using namespace pilepick::testing;

namespace {

const Eigen::Vector3d kSoda(0.066, 0.066, 0.122);

void expectInside(const SweepEstimate& e, const BinGeometry& bin) {
  for (const Eigen::Vector3d& p : {e.sweep.start, e.sweep.end}) {
    EXPECT_LE(std::abs(p.x() - bin.pose.translation().x()), 0.5 * bin.inner_size.x() - e.margin + 1e-9);
    EXPECT_LE(std::abs(p.y() - bin.pose.translation().y()), 0.5 * bin.inner_size.y() - e.margin + 1e-9);
  }
}

}  // namespace

TEST(SweepEstimator, RestingPosesLowestFirst) {
  const auto poses = restingPoses(kSoda);
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_DOUBLE_EQ(poses[0].height, 0.066);
  EXPECT_DOUBLE_EQ(poses[0].long_side, 0.122);
  EXPECT_DOUBLE_EQ(poses[2].height, 0.122);
  EXPECT_DOUBLE_EQ(poses[2].long_side, 0.066);
  EXPECT_THROW(restingPoses({0.1, -0.1, 0.1}), std::invalid_argument);
  EXPECT_THROW(restingPoses({0.1, std::nan(""), 0.1}), std::invalid_argument);
}

TEST(SweepEstimator, BigHighSegmentsHideMost) {
  Segments segs{boxSegment(1, "small", {-0.1, 0}, 0.04, 0.04, 0.05, 0.10),      // too small to cover it
                boxSegment(2, "big, low", {0.1, -0.05}, 0.14, 0.10, 0.04, 0.09),
                boxSegment(3, "big, high", {0.0, 0.07}, 0.14, 0.10, 0.06, 0.12),
                boxSegment(4, "big, on the floor", {-0.1, -0.08}, 0.14, 0.10, 0, 0.03)};
  const auto places = SweepEstimator().hidingPlaces(kSoda, segs);
  ASSERT_EQ(places.size(), 2u);
  EXPECT_EQ(places[0].segment, 2);
  EXPECT_EQ(places[1].segment, 1);
  EXPECT_NEAR(places[0].probability + places[1].probability, 1.0, 1e-12);
  EXPECT_GT(places[0].probability, places[1].probability);
  EXPECT_NE(places[0].evidence.find("could hide the target lying"), std::string::npos) << places[0].evidence;
}

TEST(SweepEstimator, LineThroughThePlaceKeepsTheMarginNearAWall) {
  // The hiding place sits in a corner: the line is pulled in to the margin.
  Segments segs{boxSegment(1, "cover", {0.13, 0.09}, 0.13, 0.10, 0.05, 0.10)};
  const BinGeometry bin;
  const SweepEstimate e = SweepEstimator({}, bin).estimate(kSoda, segs, nullptr);
  ASSERT_TRUE(e.found);
  EXPECT_NEAR(e.margin, 0.06, 1e-12);
  expectInside(e, bin);
  EXPECT_NEAR(e.sweep.direction.norm(), 1.0, 1e-12);
  EXPECT_NEAR(e.sweep.height, 0.076, 1e-12);
  EXPECT_GT((e.sweep.end - e.sweep.start).norm(), 0.05);
}

TEST(SweepEstimator, BinPoseIsHonoured) {
  BinGeometry bin;
  bin.pose.translation() = Eigen::Vector3d(1.0, 2.0, 0.5);
  Segments segs{boxSegment(1, "cover", {1.05, 2.03}, 0.13, 0.10, 0.55, 0.60)};
  const SweepEstimate e = SweepEstimator({}, bin).estimate(kSoda, segs, nullptr);
  ASSERT_TRUE(e.found);
  expectInside(e, bin);
  EXPECT_NEAR(e.sweep.start.z(), 0.5 + e.sweep.height, 1e-12);
}

TEST(SweepEstimator, OccupiedStartTurnsTheLine) {
  Segments segs{boxSegment(1, "cover", {0.0, 0.0}, 0.13, 0.10, 0.05, 0.10)};
  const SweepEstimate open = SweepEstimator().estimate(kSoda, segs, nullptr);
  ASSERT_TRUE(open.found);
  BoxOccupancy occ;
  // Fill the space around where the first choice starts.
  occ.add(aabb(open.sweep.start - Eigen::Vector3d(0.03, 0.03, 0.05), open.sweep.start + Eigen::Vector3d(0.03, 0.03, 0.05)));
  const SweepEstimate turned = SweepEstimator().estimate(kSoda, segs, &occ);
  ASSERT_TRUE(turned.found);
  EXPECT_GT((turned.sweep.start - open.sweep.start).norm(), 0.05);
  EXPECT_LT(turned.sweep.direction.dot(open.sweep.direction), 0.5);
}

TEST(SweepEstimator, ALineThatMovedNothingIsNotRepeated) {
  Segments segs{boxSegment(1, "cover", {0.02, 0.01}, 0.13, 0.10, 0.05, 0.10)};
  const SweepEstimator sweeps;
  const SweepEstimate first = sweeps.estimate(kSoda, segs, nullptr);
  ASSERT_TRUE(first.found);
  const SweepEstimate second = sweeps.estimate(kSoda, segs, nullptr, {first.sweep});
  ASSERT_TRUE(second.found);
  EXPECT_LT(second.sweep.direction.dot(first.sweep.direction), 0.9);
  // A push too: each failed one turns the next.
  std::vector<SweepAction> futile;
  for (int k = 0; k < 4; ++k) {
    const SweepEstimate push = sweeps.push(0, segs, nullptr, futile);
    ASSERT_TRUE(push.found) << k;
    for (const SweepAction& f : futile) EXPECT_LT(push.sweep.direction.dot(f.direction), 0.9) << k;
    futile.push_back(push.sweep);
  }
  // When every line has failed, one is repeated rather than none made.
  EXPECT_TRUE(sweeps.push(0, segs, nullptr, futile).found);
}

TEST(SweepEstimator, AnObjectAgainstAWallIsDraggedOffItByItsTop) {
  // A can lying along the +y wall, 1 mm from it: its top at 0.066 m.
  Segments segs{boxSegment(1, "soda_can", {0.0, 0.15 - 0.001 - 0.033}, 0.122, 0.066, 0, 0.066)};
  const SweepEstimate e = SweepEstimator().drag(0, segs);
  ASSERT_TRUE(e.found) << e.evidence.back();
  EXPECT_TRUE(e.sweep.drag);
  EXPECT_NEAR(e.sweep.direction.y(), -1.0, 1e-9);
  // The fingertips come down on the top, a little wallward of its centre, just below it.
  EXPECT_NEAR(e.sweep.start.y(), 0.116 + SweepParams{}.drag_over, 1e-9);
  EXPECT_NEAR(e.sweep.height, 0.066 - SweepParams{}.drag_press, 1e-9);
  EXPECT_NEAR((e.sweep.end - e.sweep.start).norm(), SweepParams{}.drag_length, 1e-9);
  // The closed gripper, 30 mm deep along the line, stays off the wall.
  EXPECT_LE(e.sweep.start.y() + 0.5 * GripperModel{}.palm_depth, 0.15);
  EXPECT_NE(e.evidence.back().find("+y wall 0.001 m away"), std::string::npos) << e.evidence.back();
}

TEST(SweepEstimator, OutOfACornerADragGoesOffTheWallItsTopAllows) {
  // An upright box in the -x/+y corner, its 21 x 61 mm top 2 mm and 1 mm from the walls:
  // the closed gripper cannot go diagonally (its palm would reach a wall), so it drags the
  // box off the -x wall, along the +y one.
  Segments segs{boxSegment(1, "mint_box", {-0.2 + 0.002 + 0.0105, 0.15 - 0.001 - 0.0305}, 0.021, 0.061, 0, 0.095)};
  const SweepEstimate e = SweepEstimator().drag(0, segs);
  ASSERT_TRUE(e.found) << e.evidence.back();
  EXPECT_GT(std::abs(e.sweep.direction.x()), 0.99) << e.evidence.back();
  EXPECT_GT(e.sweep.direction.x(), 0);
  // Pulled in from the wall, the start still lies over the top.
  EXPECT_GE(e.sweep.start.x() - 0.5 * GripperModel{}.palm_depth, -0.2);
  EXPECT_LE(std::abs(e.sweep.start.y() - (0.15 - 0.001 - 0.0305)), GripperModel{}.finger_thickness + SweepParams{}.drag_over);
}

TEST(SweepEstimator, NoDragAwayFromTheWallsOrTwiceTheSame) {
  const SweepEstimator sweeps;
  Segments middle{boxSegment(1, "soda_can", {0.0, 0.0}, 0.122, 0.066, 0, 0.066)};
  const SweepEstimate none = sweeps.drag(0, middle);
  EXPECT_FALSE(none.found);
  EXPECT_NE(none.evidence.back().find("no wall within"), std::string::npos) << none.evidence.back();
  Segments wall{boxSegment(1, "soda_can", {0.0, 0.116}, 0.122, 0.066, 0, 0.066)};
  const SweepEstimate first = sweeps.drag(0, wall);
  ASSERT_TRUE(first.found);
  EXPECT_FALSE(sweeps.drag(0, wall, {first.sweep}).found);
  // A push that moved nothing from the same place is another action: it does not count.
  SweepAction push = first.sweep;
  push.drag = false;
  EXPECT_TRUE(sweeps.drag(0, wall, {push}).found);
  EXPECT_THROW(sweeps.drag(1, wall), std::invalid_argument);
}
