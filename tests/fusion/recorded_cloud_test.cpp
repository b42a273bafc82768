// Depth images and unorganized clouds turned into organized frames, and the support plane
// that gives a recording without a pose its "up".
#include <gtest/gtest.h>

#include <cmath>

#include "pilepick/core/random.h"
#include "pilepick/fusion/recorded_cloud.h"
#include "pilepick/fusion/support_plane.h"

using namespace pilepick;

namespace {

CameraModel smallCamera() {
  CameraModel c;
  c.width = 80;
  c.height = 60;
  c.fx = c.fy = 75;
  c.cx = 40;
  c.cy = 30;
  return c;
}

// A tilted floor 0.6 m from the camera, and a box standing on it in the middle.
Image<float> floorWithBox(const CameraModel& c, const Eigen::Vector3d& n, double d) {
  Image<float> cloud(c.width, c.height, 3, NAN);
  for (int v = 0; v < c.height; ++v)
    for (int u = 0; u < c.width; ++u) {
      const Eigen::Vector3d ray((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1);
      double t = -d / n.dot(ray);
      if (std::abs(u - c.cx) < 10 && std::abs(v - c.cy) < 8) t -= 0.08;  // the box's top, nearer
      const Eigen::Vector3d p = t * ray;
      for (int k = 0; k < 3; ++k) cloud.data[3 * (static_cast<std::size_t>(v) * c.width + u) + k] = static_cast<float>(p[k]);
    }
  return cloud;
}

}  // namespace

TEST(RecordedCloud, DepthImagesBecomePointsOnTheirRays) {
  const CameraModel c = smallCamera();
  Image<std::uint16_t> depth(c.width, c.height, 1, 0);
  depth.data[static_cast<std::size_t>(10) * c.width + 70] = 6000;  // 0.6 m at 0.1 mm per unit
  const Image<float> cloud = cloudFromDepth(depth, 0.0001, c);
  const float* p = &cloud.data[3 * (static_cast<std::size_t>(10) * c.width + 70)];
  EXPECT_NEAR(p[2], 0.6, 1e-6);
  EXPECT_NEAR(p[0], (70 - 40) * 0.6 / 75, 1e-6);
  EXPECT_NEAR(p[1], (10 - 30) * 0.6 / 75, 1e-6);
  EXPECT_TRUE(std::isnan(cloud.data[0]));  // 0: no return
  EXPECT_THROW(cloudFromDepth(Image<std::uint16_t>(81, 60, 1, 0), 0.001, c), std::invalid_argument);
  EXPECT_THROW(cloudFromDepth(depth, 0.0, c), std::invalid_argument);
}

TEST(RecordedCloud, AShuffledCloudProjectsBackToItsPixels) {
  const CameraModel c = smallCamera();
  const Image<float> organized = floorWithBox(c, Eigen::Vector3d(0, 0.2, -1).normalized(), 0.6);
  // Shuffled into one row, with a point behind the camera and a farther twin of a pixel.
  const std::size_t n = organized.pixels();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  Rng rng(3);
  for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
  Image<float> row(static_cast<int>(n + 2), 1, 3, NAN);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) row.data[3 * i + k] = organized.data[3 * order[i] + k];
  const float* first = &organized.data[0];
  for (int k = 0; k < 3; ++k) row.data[3 * n + k] = 1.5f * first[k];  // farther, on the same ray
  row.data[3 * (n + 1)] = row.data[3 * (n + 1) + 1] = 0.f;
  row.data[3 * (n + 1) + 2] = -1.f;
  const ProjectedCloud p = projectCloud(row, {}, c);
  EXPECT_EQ(p.kept, n);
  EXPECT_EQ(p.hidden, 1u);
  EXPECT_EQ(p.outside, 1u);
  for (std::size_t i = 0; i < 3 * n; ++i) ASSERT_EQ(p.cloud.data[i], organized.data[i]) << i;
}

TEST(SupportPlane, TheFloorGivesUpAndTheCameraHeight) {
  const CameraModel c = smallCamera();
  const Eigen::Vector3d n = Eigen::Vector3d(0, 0.2, -1).normalized();
  const SupportPlane s = estimateSupportPlane(floorWithBox(c, n, 0.6));
  ASSERT_TRUE(s.found);
  EXPECT_NEAR(s.normal.dot(n), 1.0, 1e-6);  // towards the camera
  EXPECT_NEAR(s.offset, 0.6, 1e-6);
  EXPECT_LT(s.residual, 1e-6);
  EXPECT_GT(s.inliers, s.scored * 9 / 10);
  // The camera 0.6 m above the floor, and the box's top 8 cm nearer to it along the ray.
  EXPECT_NEAR(s.world_T_camera.translation().z(), 0.6, 1e-6);
  const Eigen::Vector3d up = s.world_T_camera.linear() * s.normal;
  EXPECT_NEAR(up.z(), 1.0, 1e-9);
  // Too few points: no plane.
  EXPECT_FALSE(estimateSupportPlane(Image<float>(5, 5, 3, NAN)).found);
}
