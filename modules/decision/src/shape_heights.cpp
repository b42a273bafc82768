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

ShapeOverShape shapeOverShape(const ShapeHeights& upper, const ShapeHeights& lower, double margin, double elevated,
                              double reach) {
  if (upper.cell != lower.cell) throw std::invalid_argument("shapeOverShape: the two grids' cells differ");
  ShapeOverShape out;
  out.nearest = reach;
  if (upper.empty() || lower.empty()) return out;
  const double cell = lower.cell;
  const int r = static_cast<int>(std::ceil(reach / cell));
  for (int uy = 0; uy < upper.ny; ++uy) {
    for (int ux = 0; ux < upper.nx; ++ux) {
      const std::size_t uk = static_cast<std::size_t>(uy) * upper.nx + ux;
      const float top = upper.top[uk];
      if (!std::isfinite(top)) continue;
      ++out.upper_cells;
      // The upper cell's centre in the lower grid's cell coordinates.
      const Eigen::Vector2d c = upper.origin + cell * Eigen::Vector2d(ux + 0.5, uy + 0.5);
      const int lx = static_cast<int>(std::floor((c.x() - lower.origin.x()) / cell));
      const int ly = static_cast<int>(std::floor((c.y() - lower.origin.y()) / cell));
      if (lx < -r || ly < -r || lx >= lower.nx + r || ly >= lower.ny + r) continue;
      if (lx >= 0 && ly >= 0 && lx < lower.nx && ly < lower.ny) {
        const float under = lower.top[static_cast<std::size_t>(ly) * lower.nx + lx];
        if (std::isfinite(under)) {
          if (top > under + margin) {
            ++out.above;
            out.nearest = 0;
          }
          continue;
        }
      }
      // Once a cell lies over the footprint, nothing beside it comes nearer.
      if (out.nearest == 0) continue;
      // Beside the footprint: the nearest lower cell within reach says how high it is there.
      int best = std::numeric_limits<int>::max();
      float best_top = 0;
      for (int y = std::max(ly - r, 0); y <= std::min(ly + r, lower.ny - 1); ++y)
        for (int x = std::max(lx - r, 0); x <= std::min(lx + r, lower.nx - 1); ++x) {
          const float t = lower.top[static_cast<std::size_t>(y) * lower.nx + x];
          const int d2 = (x - lx) * (x - lx) + (y - ly) * (y - ly);
          if (std::isfinite(t) && d2 < best) {
            best = d2;
            best_top = t;
          }
        }
      if (best == std::numeric_limits<int>::max()) continue;
      const double d = cell * std::sqrt(static_cast<double>(best));
      if (d < out.nearest && top > best_top + margin && upper.bottom[uk] >= best_top - elevated) out.nearest = d;
    }
  }
  return out;
}

}  // namespace pilepick
