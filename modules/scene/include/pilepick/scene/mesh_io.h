#pragma once
/// \file
/// \brief Reading user meshes (OBJ, PLY, STL) and writing PLY models (BOP's format).
#include <string>

#include "pilepick/core/mesh.h"

namespace pilepick {

/// \brief Reads a triangle mesh; the format follows the extension (.obj, .ply ASCII or
/// binary little-endian, .stl ASCII or binary). Polygons are fanned into triangles.
/// Throws InputError naming the file, the element and the problem.
TriangleMesh readMesh(const std::string& path);

/// \brief ASCII PLY of the mesh, in the units given by `scale` (BOP models: 1000, mm).
std::string encodePly(const TriangleMesh& mesh, double scale = 1.0);

}  // namespace pilepick
