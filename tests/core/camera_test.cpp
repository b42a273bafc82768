#include <gtest/gtest.h>

#include "pilepick/core/camera.h"

using namespace pilepick;

TEST(Camera, LookingStraightDownKeepsWorldYAtImageTop) {
  const Eigen::Isometry3d pose = lookAt({0, 0, 0.6}, {0, 0, 0});
  EXPECT_TRUE(pose.linear().col(2).isApprox(Eigen::Vector3d(0, 0, -1)));  // z forward
  EXPECT_TRUE(pose.linear().col(0).isApprox(Eigen::Vector3d(1, 0, 0)));   // x right
  EXPECT_TRUE(pose.linear().col(1).isApprox(Eigen::Vector3d(0, -1, 0)));  // y down = world -y
  EXPECT_NEAR(pose.linear().determinant(), 1.0, 1e-12);
}

TEST(Camera, DegenerateLookAtThrows) {
  EXPECT_THROW(lookAt({0, 0, 1}, {0, 0, 1}), std::invalid_argument);
  EXPECT_THROW(lookAt({0, 0, 1}, {0, 1, 1}), std::invalid_argument);  // up along the view
}
