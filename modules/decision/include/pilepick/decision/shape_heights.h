#pragma once
/// \file
/// \brief A shape's top and bottom over a ground grid. What the camera saw of another
/// object above a fitted shape's top, at the same (x, y), lies on that shape or over it;
/// what it saw below the shape's bottom lies under it.
#include <vector>

#include <Eigen/Core>

#include "pilepick/core/mesh.h"

namespace pilepick {

/// \brief Highest and lowest surface of a shape per ground cell (world x, y; z up).
struct ShapeHeights {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< corner of cell (0, 0)
  double cell = 0.004;                                ///< cell edge (m)
  int nx = 0, ny = 0;
  std::vector<float> top, bottom;  ///< [y * nx + x]; NaN where the shape does not reach

  bool empty() const { return nx == 0 || ny == 0; }
};

/// \brief The heights of `mesh` (world), from surface samples about `cell` / 2 apart; empty
/// for an empty mesh. Throws std::invalid_argument when `cell` <= 0.
ShapeHeights shapeHeights(const TriangleMesh& mesh, double cell = 0.004);

/// \brief Where points fall against a shape: how many lie over its footprint at all, and
/// of those how many more than `margin` above its top, or below its bottom.
struct PointsAgainstShape {
  int over_footprint = 0, above = 0, below = 0;
};

/// \brief Counts `points` (world) against `h`; non-finite points are skipped.
PointsAgainstShape pointsAgainst(const ShapeHeights& h, const std::vector<Eigen::Vector3f>& points, double margin);

}  // namespace pilepick
