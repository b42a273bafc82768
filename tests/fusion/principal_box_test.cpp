#include <gtest/gtest.h>

#include "pilepick/fusion/principal_box.h"

using namespace pilepick;

namespace {

// An axis-aligned footprint box 0.20 x 0.05 around the origin.
OrientedBox footprintBox() {
  OrientedBox b;
  b.size = {0.20, 0.05, 0.03};
  b.center = {0, 0, 0.015};
  return b;
}

}  // namespace

TEST(BoundedFootprint, CutsTheLongSideFromTheEndAwayFromTheSeenPoints) {
  const std::vector<Eigen::Vector3f> seen{{0.02f, 0, 0}, {0.08f, 0.01f, 0}};
  const OrientedBox b = boundedFootprint(footprintBox(), seen, 0.10, 0.06);
  EXPECT_NEAR(b.size.x(), 0.10, 1e-9);
  EXPECT_NEAR(b.size.y(), 0.05, 1e-9);  // already short enough
  EXPECT_NEAR(b.size.z(), 0.03, 1e-9);
  // Nearest the old centre that holds x in [0.02, 0.08]: [-0.02, 0.08].
  EXPECT_NEAR(b.center.x(), 0.03, 1e-6);  // float points
  EXPECT_NEAR(b.center.y(), 0.0, 1e-9);
  EXPECT_NEAR(b.center.z(), 0.015, 1e-9);
}

TEST(BoundedFootprint, StaysCentredWhenTheSeenPointsAllowAndFollowsTheBoxAxes) {
  OrientedBox box = footprintBox();
  box.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  box.center = {0.1, -0.2, 0.015};
  const Eigen::Vector3d along = box.rotation * Eigen::Vector3d::UnitX();
  const Eigen::Vector3f seen = (box.center + 0.01 * along).cast<float>();
  const OrientedBox b = boundedFootprint(box, {seen}, 0.12, 0.04);
  EXPECT_NEAR(b.size.x(), 0.12, 1e-9);
  EXPECT_NEAR(b.size.y(), 0.04, 1e-9);
  EXPECT_LT((b.center - box.center).norm(), 1e-9);
  EXPECT_TRUE(b.rotation.isApprox(box.rotation));
}

TEST(BoundedFootprint, KeepsTheWindowWithMostSeenPoints) {
  // Seen points wider than the class allows (a mask that took a neighbour's surface): the
  // cut keeps the dense cluster and leaves the stray ones out.
  std::vector<Eigen::Vector3f> seen{{-0.09f, 0, 0}, {-0.085f, 0, 0}};
  for (int k = 0; k <= 10; ++k) seen.push_back({0.04f + 0.005f * k, 0, 0});  // x in [0.04, 0.09]
  const OrientedBox b = boundedFootprint(footprintBox(), seen, 0.10, 0.06);
  EXPECT_NEAR(b.size.x(), 0.10, 1e-9);
  EXPECT_NEAR(b.center.x(), 0.04, 1e-6);  // [-0.01, 0.09]: nearest the centre holding the cluster
}
