#include <algorithm>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/scene/shapes.h"
#include "pilepick/sensor/depth_camera.h"
#include "bodies.h"
#include "temp_dir.h"

using namespace pilepick;

namespace {

CameraModel camera(const Eigen::Vector3d& eye, const Eigen::Vector3d& target = Eigen::Vector3d::Zero()) {
  CameraModel c;
  c.near = 0.1;
  c.far = 3.0;
  c.pose = lookAt(eye, target);
  return c;
}

Body body(const TriangleMesh& local, const Eigen::Vector3d& at, std::uint16_t instance) {
  return pilepick::testing::placedBody(local, at, instance);
}

}  // namespace

TEST(DepthCamera, PlaneAtKnownDistanceGivesExactDepth) {
  // Top face of a box at z = 0.5, seen by a tilted camera: the depth of every pixel that
  // sees it is the camera-frame z of the ray's intersection with that plane.
  const CameraModel c = camera({0.12, -0.1, 1.1});
  const DepthCamera cam(c, {body(shapes::box(0.6, 0.6, 0.02), {0, 0, 0.49}, 1)});
  const Frame f = cam.render();
  const Eigen::Isometry3d camera_T_world = c.pose.inverse();
  int checked = 0;
  for (int v = 0; v < c.height; ++v)
    for (int u = 0; u < c.width; ++u) {
      const Eigen::Vector3d dir = c.pose.linear() * Eigen::Vector3d((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1);
      const double s = (0.5 - c.pose.translation().z()) / dir.z();
      const Eigen::Vector3d hit = c.pose.translation() + s * dir;
      if (std::abs(hit.x()) > 0.299 || std::abs(hit.y()) > 0.299) continue;
      const double expected = (camera_T_world * hit).z();
      ASSERT_NEAR(f.depth.at(u, v), expected, 1e-4) << u << "," << v;
      // The organized cloud is the same point in the camera frame.
      const Eigen::Vector3d p(f.cloud.at(u, v, 0), f.cloud.at(u, v, 1), f.cloud.at(u, v, 2));
      ASSERT_NEAR((c.pose * p - hit).norm(), 0, 2e-4);
      ++checked;
    }
  EXPECT_GT(checked, 100000);
}

TEST(DepthCamera, NoReturnIsNaN) {
  const DepthCamera cam(camera({0, 0, 1}), {body(shapes::box(0.1, 0.1, 0.1), {0, 0, 0}, 1)});
  const Frame f = cam.render();
  EXPECT_TRUE(std::isnan(f.depth.at(0, 0)));
  EXPECT_TRUE(std::isnan(f.cloud.at(0, 0, 2)));
  EXPECT_EQ(f.visible.at(0, 0), 0);
  EXPECT_FALSE(std::isnan(f.depth.at(320, 240)));
}

TEST(DepthCamera, CylinderFullMaskMatchesAnalyticProjectionEvenWhenCovered) {
  // Seen along its axis, a cylinder's silhouette is its nearer cap: a disk of radius
  // f r / z_top pixels. A plate over half of it changes the visible mask, not the full one.
  const double r = 0.04, h = 0.1, z_top = 0.4;
  const CameraModel c = camera({0, 0, 0.5});
  const TriangleMesh cyl = shapes::cylinder(r, h, 48);
  const double expected = M_PI * std::pow(c.fx * r / z_top, 2);
  for (bool covered : {false, true}) {
    SCOPED_TRACE(covered ? "covered" : "alone");
    std::vector<Body> bodies{body(cyl, {0, 0, 0.05}, 1)};
    if (covered) bodies.push_back(body(shapes::box(0.1, 0.1, 0.005), {0.05, 0, 0.11}, 2));
    const Frame f = DepthCamera(c, bodies).render();
    const double area = static_cast<double>(countPixels(f.objects[0].full));
    EXPECT_NEAR(area / expected, 1.0, 0.01);
    const double visible = static_cast<double>(countPixels(f.visibleMask(0)));
    if (covered)
      EXPECT_LT(visible, 0.6 * area);
    else
      EXPECT_EQ(visible, area);
  }
}

TEST(DepthCamera, HiddenObjectHasEmptyVisibleMaskAndItsOwnFullMask) {
  const CameraModel c = camera({0.05, 0.02, 0.8});
  const Body small = body(shapes::box(0.05, 0.04, 0.03), {0, 0, 0.015}, 1);
  const Body lid = body(shapes::box(0.2, 0.2, 0.01), {0, 0, 0.05}, 2);
  const Frame alone = DepthCamera(c, {small}).render();
  const Frame both = DepthCamera(c, {small, lid}).render();
  EXPECT_EQ(countPixels(both.visibleMask(0)), 0u);
  EXPECT_GT(countPixels(both.objects[0].full), 1000u);
  EXPECT_EQ(both.objects[0].full.data, alone.objects[0].full.data);
}

TEST(DepthCamera, VisibleMasksPartitionTheInstanceMapAndLieInsideFullMasks) {
  const Catalog catalog = Catalog::load(pilepick::testing::sourcePath("configs/catalog.yaml"));
  const Scene scene = loadScene(pilepick::testing::sourcePath("datasets/scenes/demo.yaml"), catalog);
  const Frame f = renderScene(scene, catalog);
  ASSERT_EQ(f.objects.size(), 12u);
  std::vector<int> owners(f.visible.pixels(), 0);
  std::size_t hidden = 0, partly = 0;
  for (std::size_t i = 0; i < f.objects.size(); ++i) {
    const Mask visible = f.visibleMask(i);
    EXPECT_TRUE(isSubset(visible, f.objects[i].full)) << f.objects[i].class_name;
    for (std::size_t p = 0; p < visible.data.size(); ++p) owners[p] += visible.data[p];
    const std::size_t vis = countPixels(visible), all = countPixels(f.objects[i].full);
    hidden += vis == 0;
    partly += vis > 0 && vis < 0.95 * all;
  }
  for (std::size_t p = 0; p < owners.size(); ++p) ASSERT_EQ(owners[p], f.visible.data[p] ? 1 : 0);
  // What the default scene promises: one object hidden, at least four partly covered.
  EXPECT_EQ(hidden, 1u);
  EXPECT_GE(partly, 4u);
}

TEST(DepthCamera, SameFrameWhateverTheThreadCount) {
  const Catalog catalog = Catalog::load(pilepick::testing::sourcePath("configs/catalog.yaml"));
  Scene scene = loadScene(pilepick::testing::sourcePath("datasets/scenes/demo.yaml"), catalog);
  scene.camera.noise.enabled = true;
  scene.camera.noise.seed = 5;
  const DepthCamera cam(scene.camera, bodiesOf(scene, catalog));
  RenderOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const Frame a = cam.render(one), b = cam.render(two);
  EXPECT_EQ(std::memcmp(a.depth.data.data(), b.depth.data.data(), a.depth.data.size() * 4), 0);
  EXPECT_EQ(a.rgb.data, b.rgb.data);
  EXPECT_EQ(a.visible.data, b.visible.data);
  for (std::size_t i = 0; i < a.objects.size(); ++i) EXPECT_EQ(a.objects[i].full.data, b.objects[i].full.data);
}

// Embree casts a 16-ray packet as narrower ones when the CPU has no AVX-512 (8 wide with
// AVX2, 4 with SSE): the all-hits filter must put each hit in its own pixel whatever the
// width. The CPU's own width stays the reference for bytes: the datasets' determinism
// holds on one machine kind.
TEST(DepthCamera, SameFrameWhateverTheSimdWidth) {
  const Catalog catalog = Catalog::load(pilepick::testing::sourcePath("configs/catalog.yaml"));
  const Scene scene = loadScene(pilepick::testing::sourcePath("datasets/scenes/demo.yaml"), catalog);
  const Frame wide = DepthCamera(scene.camera, bodiesOf(scene, catalog)).render();
  std::size_t seen = 0;
  for (const auto& o : wide.objects) seen += std::count(o.full.data.begin(), o.full.data.end(), 1) > 0;
  EXPECT_EQ(seen, wide.objects.size());
  for (const char* isa : {"max_isa=avx2", "max_isa=sse4.2"}) {
    SCOPED_TRACE(isa);
    const Frame narrow = DepthCamera(scene.camera, bodiesOf(scene, catalog), isa).render();
    // Narrower SIMD rounds the hit distance differently (no FMA) in the last bits.
    std::size_t off = 0;
    float worst = 0;
    for (std::size_t p = 0; p < wide.depth.data.size(); ++p) {
      const float a = wide.depth.data[p], b = narrow.depth.data[p];
      if (std::isnan(a) || std::isnan(b)) {
        off += std::isnan(a) != std::isnan(b);
        continue;
      }
      worst = std::max(worst, std::abs(a - b));
    }
    EXPECT_EQ(off, 0u);
    EXPECT_LT(worst, 1e-5f);
    EXPECT_EQ(wide.visible.data, narrow.visible.data);
    ASSERT_EQ(wide.objects.size(), narrow.objects.size());
    for (std::size_t i = 0; i < wide.objects.size(); ++i) EXPECT_EQ(wide.objects[i].full.data, narrow.objects[i].full.data);
  }
}

TEST(DepthCamera, DepthOnlyAgreesWithTheFullPass) {
  const Catalog catalog = Catalog::load(pilepick::testing::sourcePath("configs/catalog.yaml"));
  const Scene scene = loadScene(pilepick::testing::sourcePath("datasets/scenes/demo.yaml"), catalog);
  const DepthCamera cam(scene.camera, bodiesOf(scene, catalog));
  RenderOptions depth_only;
  depth_only.masks = depth_only.rgb = false;
  const Frame a = cam.render(depth_only), b = cam.render();
  EXPECT_TRUE(a.objects.empty());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.depth.data.size(); ++i)
    differ += !(a.depth.data[i] == b.depth.data[i] || (std::isnan(a.depth.data[i]) && std::isnan(b.depth.data[i])));
  EXPECT_EQ(differ, 0u);
}
