#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <gtest/gtest.h>

#include "pilepick/core/mesh_sampling.h"
#include "pilepick/core/mesh_stacking.h"
#include "pilepick/decision/shape_fit.h"
#include "pilepick/scene/shapes.h"
#include "pilepick/sensor/depth_camera.h"

using namespace pilepick;

namespace {

constexpr int kCan = 2, kBox = 8;

TriangleMesh canMesh() { return shapes::cylinder(0.033, 0.122, 48); }
TriangleMesh boxMesh() { return shapes::box(0.095, 0.061, 0.021); }

Body bodyAt(const TriangleMesh& local, const Eigen::Isometry3d& pose, std::uint16_t instance) {
  Body b;
  b.pose = pose;
  b.mesh = transformed(local, pose);
  b.local_box = bounds(local);
  b.instance = instance;
  b.class_name = "thing" + std::to_string(instance);
  return b;
}

Eigen::Isometry3d pose(const Eigen::Vector3d& at, const Eigen::Matrix3d& r = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = r;
  p.translation() = at;
  return p;
}

// A can lying on its side, turned about the vertical.
Eigen::Isometry3d lyingCan(const Eigen::Vector2d& centre_xy, double yaw) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                            Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return pose({centre_xy.x(), centre_xy.y(), 0.033}, r);
}

struct Seen {
  CameraModel camera;
  Frame frame;
  Segments segments;
};

// Renders the bodies over a floor from above and makes one segment per object (not the
// floor): its class, its seen points in the world frame and its true full mask.
Seen look(const std::vector<std::pair<int, Body>>& objects) {
  Seen s;
  s.camera.near = 0.1;
  s.camera.far = 2.0;
  s.camera.pose = lookAt({0.02, -0.03, 0.6}, {0, 0, 0});
  std::vector<Body> bodies;
  for (const auto& [cls, b] : objects) bodies.push_back(b);
  bodies.push_back(bodyAt(shapes::box(0.6, 0.6, 0.02), pose({0, 0, -0.01}), static_cast<std::uint16_t>(objects.size() + 1)));
  const DepthCamera camera(s.camera, bodies);
  s.frame = camera.render();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    Segment seg;
    seg.instance = static_cast<int>(i);
    seg.class_id = objects[i].first;
    seg.full = s.frame.objects[i].full;
    seg.visible = s.frame.visibleMask(i);
    for (int v = 0; v < s.camera.height; ++v)
      for (int u = 0; u < s.camera.width; ++u) {
        if (!seg.visible.at(u, v)) continue;
        const Eigen::Vector3d c(s.frame.cloud.at(u, v, 0), s.frame.cloud.at(u, v, 1), s.frame.cloud.at(u, v, 2));
        if (c.allFinite()) seg.points.push_back((s.camera.pose * c).cast<float>());
      }
    s.segments.push_back(std::move(seg));
  }
  return s;
}

// Mean distance from the true shape's surface to the fitted one's: how far off the fit is,
// whatever symmetry the shape has.
double shapeError(const TriangleMesh& truth, const TriangleMesh& fitted) {
  const auto a = sampleSurface(truth, 0.005), b = sampleSurface(fitted, 0.003);
  double sum = 0;
  for (const auto& p : a) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& q : b) best = std::min(best, (p - q).squaredNorm());
    sum += std::sqrt(best);
  }
  return sum / static_cast<double>(a.size());
}

ShapeFitter fitter() { return ShapeFitter({{kCan, canMesh()}, {kBox, boxMesh()}}); }

}  // namespace

TEST(ShapeFit, ALyingCanSeenFromAboveIsPlacedWhereItLies) {
  const Eigen::Isometry3d truth = lyingCan({0.03, 0.02}, 0.5);
  const Seen s = look({{kCan, bodyAt(canMesh(), truth, 1)}});
  const BinGeometry floor;
  const ShapeFit f = fitter().fit(s.segments[0], {&s.camera, &s.frame.depth}, &floor);
  ASSERT_TRUE(f.fitted);
  const TriangleMesh fitted = transformed(canMesh(), f.pose);
  EXPECT_LT(shapeError(transformed(canMesh(), truth), fitted), 0.002);
  // The seen points lie on it; at most a pixel's rim of it strays past its outline.
  EXPECT_LT(f.residual, 0.001);
  EXPECT_LT(f.in_front, 0.05);
  EXPECT_LT(f.outside_mask, 0.05);
  EXPECT_EQ(f.below_floor, 0.0);
}

TEST(ShapeFit, ABoxLyingAcrossAHalfHiddenCanIsFoundOnTopOfIt) {
  const Eigen::Isometry3d can = lyingCan({0.0, 0.0}, 0.3);
  // The box rests across the can's middle, turned against it.
  const Eigen::Isometry3d box = pose({0.005, 0.0, 0.066 + 0.0105}, Eigen::AngleAxisd(1.6, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  const Seen s = look({{kCan, bodyAt(canMesh(), can, 1)}, {kBox, bodyAt(boxMesh(), box, 2)}});
  const BinGeometry floor;
  const ShapeFits fits = fitter().fitAll(s.segments, {&s.camera, &s.frame.depth}, &floor);
  ASSERT_EQ(fits.fits.size(), 2u);
  ASSERT_TRUE(fits.fits[0].fitted);
  ASSERT_TRUE(fits.fits[1].fitted);
  EXPECT_LT(shapeError(transformed(canMesh(), can), fits.fits[0].mesh), 0.004);
  EXPECT_LT(shapeError(transformed(boxMesh(), box), fits.fits[1].mesh), 0.003);
  EXPECT_EQ(fits.blockers[0], std::vector<int>{1});
  EXPECT_TRUE(fits.blockers[1].empty());
  EXPECT_EQ(fits.clear_blockers[0], std::vector<int>{1});
  // The truth's own test on the true shapes says the same.
  EXPECT_EQ(directBlockers({transformed(canMesh(), can), transformed(boxMesh(), box)})[0], std::vector<int>{1});
}

// The can's segment also took the seen top of a box lying beside it: those points lie far
// off the can and swell the residual, while the can's own points still lie on its fit.
TEST(ShapeFit, ANeighboursPointsInASegmentAreNotItsFitsInliers) {
  const Eigen::Isometry3d can = lyingCan({0.0, 0.0}, 0.0);
  const Eigen::Isometry3d box = pose({0.0, 0.085, 0.0105});
  const Seen s = look({{kCan, bodyAt(canMesh(), can, 1)}, {kBox, bodyAt(boxMesh(), box, 2)}});
  Segment both = s.segments[0];
  const std::size_t own = both.points.size();
  const std::size_t taken = own / 4;  // a fifth of the segment is the box's
  for (std::size_t k = 0; k < taken; ++k) both.points.push_back(s.segments[1].points[k * s.segments[1].points.size() / taken]);
  const BinGeometry floor;
  const ShapeFit clean = fitter().fit(s.segments[0], {&s.camera, &s.frame.depth}, &floor);
  const ShapeFit f = fitter().fit(both, {&s.camera, &s.frame.depth}, &floor);
  ASSERT_TRUE(clean.fitted);
  ASSERT_TRUE(f.fitted);
  EXPECT_GT(clean.inlier_share, 0.98);
  EXPECT_LT(clean.inlier_residual, 0.001);
  EXPECT_GT(f.residual, 0.004);
  EXPECT_LT(shapeError(transformed(canMesh(), can), transformed(canMesh(), f.pose)), 0.004);
  const double own_share = static_cast<double>(own) / static_cast<double>(both.points.size());
  EXPECT_NEAR(f.inlier_share, own_share, 0.05);
  EXPECT_LT(f.inlier_residual, 0.002);
}

TEST(ShapeFit, WithoutTheFullMaskOrTheDepthItStillFitsWhatItSees) {
  const Eigen::Isometry3d truth = lyingCan({-0.04, 0.03}, -0.8);
  Seen s = look({{kCan, bodyAt(canMesh(), truth, 1)}});
  s.segments[0].full = Mask();
  const ShapeFit f = fitter().fit(s.segments[0], {&s.camera, nullptr}, nullptr);
  ASSERT_TRUE(f.fitted);
  EXPECT_LT(shapeError(transformed(canMesh(), truth), transformed(canMesh(), f.pose)), 0.004);
  EXPECT_EQ(f.outside_mask, 0.0);
  EXPECT_EQ(f.in_front, 0.0);
}

TEST(ShapeFit, WhatCannotBeFittedIsSaidSoAndStacksWithNothing) {
  const Seen s = look({{kCan, bodyAt(canMesh(), lyingCan({0, 0}, 0), 1)}});
  Segment unknown = s.segments[0];
  unknown.class_id = 42;  // no mesh for it
  Segment glimpse = s.segments[0];
  glimpse.points.resize(5);
  const ShapeFits fits = fitter().fitAll({unknown, glimpse, s.segments[0]}, {&s.camera, &s.frame.depth}, nullptr);
  ASSERT_EQ(fits.fits.size(), 3u);
  EXPECT_FALSE(fits.fits[0].fitted);
  EXPECT_FALSE(fits.fits[1].fitted);
  EXPECT_TRUE(fits.fits[0].mesh.triangles.empty());
  EXPECT_TRUE(fits.fits[2].fitted);
  for (const auto& b : fits.blockers) EXPECT_TRUE(b.empty());
  // Points that are not numbers are left out, and too few numbers fit nothing.
  Segment holes = s.segments[0];
  for (std::size_t k = 0; k < holes.points.size(); k += 2) holes.points[k].x() = std::numeric_limits<float>::quiet_NaN();
  const ShapeFit f = fitter().fit(holes, {&s.camera, &s.frame.depth}, nullptr);
  ASSERT_TRUE(f.fitted);
  EXPECT_TRUE(f.pose.matrix().allFinite());
  EXPECT_LT(f.residual, 0.001);
  for (auto& q : holes.points) q.y() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(fitter().fit(holes, {&s.camera, &s.frame.depth}, nullptr).fitted);
}

TEST(ShapeFit, TheSameViewGivesTheSameFit) {
  const Seen s = look({{kCan, bodyAt(canMesh(), lyingCan({0.02, -0.01}, 1.1), 1)}});
  const ShapeFitter a = fitter(), b = fitter();
  const ShapeFit x = a.fit(s.segments[0], {&s.camera, &s.frame.depth}, nullptr);
  const ShapeFit y = b.fit(s.segments[0], {&s.camera, &s.frame.depth}, nullptr);
  EXPECT_TRUE(x.pose.matrix() == y.pose.matrix());
  EXPECT_EQ(x.residual, y.residual);
}

TEST(ShapeFit, ParametersThatCannotWorkAreRejected) {
  ShapeFitParams p;
  p.spacing = 0;
  EXPECT_THROW(ShapeFitter({{kCan, canMesh()}}, p), std::invalid_argument);
  p = {};
  p.kept = 0;
  EXPECT_THROW(ShapeFitter({{kCan, canMesh()}}, p), std::invalid_argument);
  p = {};
  p.reach = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ShapeFitter({{kCan, canMesh()}}, p), std::invalid_argument);
  p = {};
  p.inlier_distance = 0;
  EXPECT_THROW(ShapeFitter({{kCan, canMesh()}}, p), std::invalid_argument);
}
