#include <gtest/gtest.h>

#include "pilepick/core/mesh.h"

using namespace pilepick;

namespace {
// A unit tetrahedron with outward-facing triangles.
TriangleMesh tetrahedron() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}
}  // namespace

TEST(Mesh, ClosedTetrahedronHasItsVolume) {
  const TriangleMesh t = tetrahedron();
  EXPECT_TRUE(isClosed(t));
  EXPECT_NEAR(signedVolume(t), 1.0 / 6.0, 1e-9);
}

TEST(Mesh, OpenOrInconsistentMeshIsNotClosed) {
  TriangleMesh open = tetrahedron();
  open.triangles.pop_back();
  EXPECT_FALSE(isClosed(open));
  TriangleMesh flipped = tetrahedron();
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_FALSE(isClosed(flipped));
}

TEST(Mesh, TransformScalesThenPoses) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(1, 2, 3);
  const TriangleMesh t = transformed(tetrahedron(), pose, 2.0);
  EXPECT_NEAR(signedVolume(t), 8.0 / 6.0, 1e-6);
  EXPECT_TRUE(bounds(t).min().isApprox(Eigen::Vector3f(1, 2, 3)));
  EXPECT_TRUE(bounds(t).max().isApprox(Eigen::Vector3f(3, 4, 5)));
}

TEST(Mesh, AppendReindexes) {
  TriangleMesh a = tetrahedron();
  a.append(tetrahedron());
  EXPECT_EQ(a.vertices.size(), 8u);
  EXPECT_EQ(a.triangles.back()[2], 7u);
  EXPECT_TRUE(isClosed(a));
}
