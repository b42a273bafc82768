#include "pilepick/decision/shape_heights.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "pilepick/core/mesh_sampling.h"

namespace pilepick {

ShapeHeights shapeHeights(const TriangleMesh& mesh, double cell) {
  if (!(cell > 0)) throw std::invalid_argument("shapeHeights: cell must be positive");
  ShapeHeights h;
  h.cell = cell;
  if (mesh.triangles.empty()) return h;
  // Samples closer than a cell leave no cell under a face without one.
  const std::vector<Eigen::Vector3d> samples = sampleSurface(mesh, 0.5 * cell);
  Eigen::AlignedBox2d box;
  for (const auto& p : samples)
    if (p.allFinite()) box.extend(p.head<2>());
  if (box.isEmpty()) return h;
  h.origin = box.min();
  h.nx = static_cast<int>(std::floor(box.sizes().x() / cell)) + 1;
  h.ny = static_cast<int>(std::floor(box.sizes().y() / cell)) + 1;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  h.top.assign(static_cast<std::size_t>(h.nx) * h.ny, nan);
  h.bottom = h.top;
  for (const auto& p : samples) {
    if (!p.allFinite()) continue;
    const int x = std::clamp(static_cast<int>((p.x() - h.origin.x()) / cell), 0, h.nx - 1);
    const int y = std::clamp(static_cast<int>((p.y() - h.origin.y()) / cell), 0, h.ny - 1);
    const std::size_t k = static_cast<std::size_t>(y) * h.nx + x;
    const float z = static_cast<float>(p.z());
    // NaN compares false: the first sample of a cell sets both.
    if (!(h.top[k] >= z)) h.top[k] = z;
    if (!(h.bottom[k] <= z)) h.bottom[k] = z;
  }
  return h;
}

PointsAgainstShape pointsAgainst(const ShapeHeights& h, const std::vector<Eigen::Vector3f>& points, double margin) {
  PointsAgainstShape out;
  if (h.empty()) return out;
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    const double fx = (p.x() - h.origin.x()) / h.cell, fy = (p.y() - h.origin.y()) / h.cell;
    if (fx < 0 || fy < 0 || fx >= h.nx || fy >= h.ny) continue;
    const std::size_t k = static_cast<std::size_t>(fy) * h.nx + static_cast<std::size_t>(fx);
    if (!std::isfinite(h.top[k])) continue;
    ++out.over_footprint;
    if (p.z() > h.top[k] + margin) ++out.above;
    else if (p.z() < h.bottom[k] - margin) ++out.below;
  }
  return out;
}

}  // namespace pilepick
