#pragma once
/// \file
/// \brief Deterministic points on a mesh's surface, for geometric tests on shapes.
#include <vector>

#include <Eigen/Geometry>

#include "pilepick/core/mesh.h"

namespace pilepick {

/// \brief Deterministic points on the surface of `mesh` (its units), about `spacing`
/// apart: every vertex, then each triangle scanned in rows parallel to its longest edge,
/// so thin slivers get few points and the count follows the area. Edge points shared by
/// neighbouring triangles repeat. With `normals`, it gets each point's outward unit normal:
/// its triangle's, or for a vertex its triangles' weighted by area (zero on a degenerate
/// triangle). Throws std::invalid_argument when `spacing` <= 0.
std::vector<Eigen::Vector3d> sampleSurface(const TriangleMesh& mesh, double spacing,
                                           std::vector<Eigen::Vector3d>* normals = nullptr);

/// \brief Appends to `out` the points sampleSurface would make on the triangles of `mesh`
/// that reach into `clip`, only those inside it (vertices aside): a small volume of a large
/// scene costs what it holds, not what the scene holds.
void sampleSurfaceNear(const TriangleMesh& mesh, double spacing, const Eigen::AlignedBox3d& clip,
                       std::vector<Eigen::Vector3d>& out);

}  // namespace pilepick
