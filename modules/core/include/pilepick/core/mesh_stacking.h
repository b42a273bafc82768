#pragma once
/// \file
/// \brief Which shapes lie on which: the relation that decides what must be lifted first.
#include <vector>

#include "pilepick/core/mesh.h"

namespace pilepick {

/// \brief For each object i (world meshes, z up), the objects j != i that must be removed
/// before i can be lifted straight up: some point of j lies more than `tolerance` above
/// i's surface at the same (x, y), at least `tolerance` inside i's footprint (so objects
/// that merely touch or interpenetrate by less than `tolerance` do not block each other).
/// j is sampled about `spacing` apart. Both directions are reported when two objects
/// interlock. Each list is sorted ascending. Throws std::invalid_argument when `spacing` <= 0.
std::vector<std::vector<int>> directBlockers(const std::vector<TriangleMesh>& objects, double tolerance = 0.002,
                                             double spacing = 0.003);

/// \brief directBlockers at each of `tolerances`, in order, sampling and indexing the
/// meshes once.
std::vector<std::vector<std::vector<int>>> directBlockersAt(const std::vector<TriangleMesh>& objects,
                                                           const std::vector<double>& tolerances, double spacing = 0.003);

}  // namespace pilepick
