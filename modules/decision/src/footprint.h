#pragma once
// Footprints: convex polygons in the world xy plane, what a box covers seen from above.
// The lift corridor, box overlaps and hiding places are all questions about them.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "pilepick/core/oriented_box.h"

namespace pilepick::footprint {

using Polygon = std::vector<Eigen::Vector2d>;  // convex, counter-clockwise

// The 8 corners of a box.
std::array<Eigen::Vector3d, 8> corners(const OrientedBox& box);

// Highest and lowest corner heights.
double top(const OrientedBox& box);
double bottom(const OrientedBox& box);

// True when the box has a finite, non-zero horizontal extent (fusion estimated it).
bool valid(const OrientedBox& box);

// Convex hull (Andrew's monotone chain), counter-clockwise; collinear points dropped.
Polygon hull(std::vector<Eigen::Vector2d> points);

// The box's 8 corners projected onto xy, grown by `margin` along its own axes first.
Polygon ofBox(const OrientedBox& box, double margin = 0);

double area(const Polygon& p);

// True when `q` lies inside or on the convex polygon.
bool contains(const Polygon& p, const Eigen::Vector2d& q);

// The part of `subject` inside the convex `clip` (Sutherland-Hodgman).
Polygon intersect(const Polygon& subject, const Polygon& clip);

// [min, max] of the polygon's vertices projected on `axis`; {0, 0} when empty.
Eigen::Vector2d extent(const Polygon& p, const Eigen::Vector2d& origin, const Eigen::Vector2d& axis);

// The smallest-area rectangle holding the polygon: {long side, short side}. Rotating
// calipers on the hull edges; a hull has at most 8 vertices here, so a plain loop.
Eigen::Vector2d rectangleSides(const Polygon& p);

// A rectangle centred at `center`, `length` along `axis`, `width` across it.
Polygon rectangle(const Eigen::Vector2d& center, const Eigen::Vector2d& axis, double length, double width);

}  // namespace pilepick::footprint
