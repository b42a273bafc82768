#pragma once
/// \file
/// \brief What stands in the way of each segment's top-down grasps. Something lying on an
/// object stops the fingers beside it too, so this is evidence for the blocking judge.
#include <vector>

#include "pilepick/core/action.h"
#include "pilepick/core/occupancy_query.h"
#include "pilepick/core/segments.h"

namespace pilepick {

class GraspEstimator;

/// \brief Per segment, from its grasp candidates.
struct GraspWays {
  std::vector<std::vector<GraspCandidate>> candidates;  ///< [i]: GraspEstimator::estimate of i, kept for the decision
  std::vector<char> graspable;              ///< [i]: i has a feasible jaw candidate
  std::vector<std::vector<double>> in_way;  ///< [i][j]: share of i's jaw candidates that j is in the way of
};

/// \brief GraspWays of every segment of `segments`, with `grasps` against `occupancy`, the
/// segments on up to `threads` threads (0: one per core); the result does not depend on them.
GraspWays graspWays(const Segments& segments, const GraspEstimator& grasps, const OccupancyQuery& occupancy,
                    int threads = 1);

}  // namespace pilepick
