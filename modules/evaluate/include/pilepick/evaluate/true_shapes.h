#pragma once
/// \file
/// \brief Ground truth from the simulator's true shapes (world-frame meshes), for scoring
/// the decision-maker: which objects block which from being lifted straight up, and
/// whether a grasp really closes on its object without hitting anything.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "pilepick/core/grasp_check.h"
#include "pilepick/core/mesh.h"
#include "pilepick/core/mesh_sampling.h"
#include "pilepick/core/mesh_stacking.h"

namespace pilepick {

/// \brief Everything that must go before `target` can be lifted: the transitive closure
/// of `direct` from `target`, sorted, without `target` itself (even within a cycle).
/// Throws std::out_of_range for a target or blocker index outside `direct`.
std::vector<int> allBlockers(const std::vector<std::vector<int>>& direct, int target);

/// \brief `direct` with every mutual pair dropped (i blocks j and j blocks i): interlocked
/// objects cannot be lifted one before the other, so taking either first is the only
/// possible move and neither may count as blocked by the other. Longer cycles stay.
/// Throws std::out_of_range for a blocker index outside `direct`.
std::vector<std::vector<int>> withoutInterlocks(const std::vector<std::vector<int>>& direct);

/// \brief True when every direct blocker of object `i` is removed. `removed[j]` != 0 marks
/// j as removed; indices beyond `removed` count as not removed. Throws std::out_of_range
/// when `i` is outside `direct`.
bool liftable(int i, const std::vector<std::vector<int>>& direct, const std::vector<char>& removed);

/// \brief True when taking object `g` next is right: nothing in `lift` (direct blockers
/// without interlocks) lies on it, and it is of the `target` class or among everything
/// that must go before some object of that class (`direct`). `classes[i]`: object i's
/// class. False for a negative `g`; throws std::out_of_range for one beyond the objects.
bool rightPick(int g, const std::vector<std::string>& classes, const std::string& target,
               const std::vector<std::vector<int>>& direct, const std::vector<std::vector<int>>& lift);

}  // namespace pilepick
