#pragma once
/// \file
/// \brief Indexed triangle meshes: the shape of every object, bin and gripper part.
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

namespace pilepick {

/// \brief An indexed triangle mesh. Triangles wind counter-clockwise seen from outside.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Matrix<std::uint32_t, 3, 1>> triangles;

  /// \brief Appends `other`, re-indexing its triangles.
  void append(const TriangleMesh& other);
};

/// \brief The mesh with every vertex mapped through `pose` after scaling by `scale`.
TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Isometry3d& pose, double scale = 1.0);

/// \brief Axis-aligned bounds of the vertices (empty box for an empty mesh).
Eigen::AlignedBox3f bounds(const TriangleMesh& mesh);

/// \brief True when every edge is shared by exactly two triangles that traverse it in
/// opposite directions: the surface is closed and consistently oriented.
bool isClosed(const TriangleMesh& mesh);

/// \brief Enclosed volume (divergence theorem); positive for outward-facing triangles.
double signedVolume(const TriangleMesh& mesh);

}  // namespace pilepick
