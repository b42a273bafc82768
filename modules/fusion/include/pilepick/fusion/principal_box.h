#pragma once
/// \file
/// \brief Oriented boxes from principal axes: the tight box of a point set along the
/// eigenvectors of its covariance.
#include <vector>

#include <Eigen/Core>

#include "pilepick/core/oriented_box.h"

namespace pilepick {

/// \brief Box along the principal axes of `points`; the axis nearest world z comes third
/// and points up, the first is the longest of the other two. An empty set gives a
/// zero box at the origin.
OrientedBox principalBox(const std::vector<Eigen::Vector3f>& points);

/// \brief Rectangle along the principal axes of points in the plane z = const (their z is
/// ignored), spanning `z_min`..`z_max`: a footprint extruded vertically.
OrientedBox principalFootprint(const std::vector<Eigen::Vector3f>& points, double z_min, double z_max);

/// \brief `box` (a vertical footprint box) cut down so its longer side is at most `longest`
/// and its shorter at most `second`. Along each side it keeps the window holding the most
/// of `anchor` (the seen points), placed as near the old centre as that allows: what a side
/// loses comes off the end away from what is seen. Sides already short enough stay.
OrientedBox boundedFootprint(const OrientedBox& box, const std::vector<Eigen::Vector3f>& anchor, double longest,
                             double second);

}  // namespace pilepick
