#pragma once
/// \file
/// \brief Procedural closed meshes for the built-in object classes. Every shape is
/// centred on its bounding box, with local z along its axis of symmetry, in metres.
#include <utility>
#include <vector>

#include "pilepick/core/mesh.h"

namespace pilepick::shapes {

/// \brief Points whose convex hull is one convex piece of a concave shape.
using ConvexPart = std::vector<Eigen::Vector3f>;

/// \brief Box of the given edge lengths.
TriangleMesh box(double sx, double sy, double sz);

/// \brief Closed surface of revolution about z. `profile` lists (radius, z) from a point
/// on the axis, round the section, to another point on the axis.
TriangleMesh revolution(const std::vector<std::pair<double, double>>& profile, int segments);

/// \brief Solid cylinder.
TriangleMesh cylinder(double radius, double height, int segments);

/// \brief An open-topped vessel (bowl, cup, mug body): a revolved wall of thickness
/// `wall` whose outer radius goes from `bottom_radius` to `top_radius`; `rounding`
/// in [0, 1] bends the wall towards a hemisphere (bowls). When `parts` is given, it
/// receives a convex decomposition for physics: the base slab and wall patches.
TriangleMesh vessel(double bottom_radius, double top_radius, double height, double wall,
                    double rounding, int segments, std::vector<ConvexPart>* parts = nullptr);

/// \brief Tube of radius `tube` swept along a half circle of radius `arc` in the xz
/// plane, bulging towards +x, closed with caps (a mug handle). `parts` receives four
/// convex pieces along the arc.
TriangleMesh handle(double arc, double tube, int segments, std::vector<ConvexPart>* parts = nullptr);

/// \brief Bottle: body, shoulder, neck and cap, flattened along y by `flatten` (1 = round).
TriangleMesh bottle(double radius, double height, double neck_radius, double neck_height,
                    double flatten, int segments);

/// \brief Translates the mesh (and `parts`) so that the mesh's bounding box is centred
/// on the origin; returns the translation applied.
Eigen::Vector3f centre(TriangleMesh& mesh, std::vector<ConvexPart>* parts = nullptr);

/// \brief Moves every point of `parts` by `offset`.
void translate(std::vector<ConvexPart>& parts, const Eigen::Vector3f& offset);

}  // namespace pilepick::shapes
