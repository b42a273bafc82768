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
