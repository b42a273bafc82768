#include <cmath>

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

TEST(Camera, PixelOfInvertsThePixelRay) {
  CameraModel c;
  c.pose = lookAt({0.02, -0.03, 0.6}, {0, 0, 0});
  // The point 0.4 m along the ray of pixel (100, 350) projects back onto that pixel.
  const Eigen::Vector3d ray = c.pose.linear() * Eigen::Vector3d((100 - c.cx) / c.fx, (350 - c.cy) / c.fy, 1.0);
  const auto px = pixelOf(c, c.pose.translation() + 0.4 * ray);
  ASSERT_TRUE(px.has_value());
  EXPECT_EQ(*px, Eigen::Vector2i(100, 350));
  // Off the image is still a pixel; behind the camera is none.
  EXPECT_EQ(pixelOf(c, c.pose.translation() + 0.4 * (c.pose.linear() * Eigen::Vector3d(2, 0, 1))),
            Eigen::Vector2i(static_cast<int>(std::lround(2 * c.fx + c.cx)), static_cast<int>(std::lround(c.cy))));
  EXPECT_FALSE(pixelOf(c, c.pose.translation() - 0.4 * ray).has_value());
}
