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

/// \brief One fitted shape against another, cell by cell. A shape resting on another rises
/// above its top over their common cells; fitted a few millimetres off, the two may not
/// share a cell at all, but the upper one still stands beside the lower one at its top's
/// height.
struct ShapeOverShape {
  int upper_cells = 0;  ///< cells the upper shape reaches
  int above = 0;        ///< of those over the lower's footprint, how many rise more than the margin above its top
  /// \brief Horizontal distance (m) from the lower's footprint to the nearest cell of the upper
  /// shape that is above its top there: 0 when `above` > 0. A cell beside the footprint counts
  /// when its top rises more than the margin above the nearest lower cell's top and its bottom
  /// lies no more than `elevated` below that top (the shape is up at that height, not standing
  /// on the floor beside it). `reach` when no cell within reach is.
  double nearest = 0;
};

/// \brief Sets `upper` against `lower` (cells within `reach` of lower's footprint); throws
/// std::invalid_argument when the two grids' cells differ.
ShapeOverShape shapeOverShape(const ShapeHeights& upper, const ShapeHeights& lower, double margin, double elevated,
                              double reach);

}  // namespace pilepick
