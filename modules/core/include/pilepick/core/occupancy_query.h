#pragma once
/// \file
/// \brief What the decision-maker and the planner ask of the pile's occupancy, without
/// depending on how it is stored.
#include "pilepick/core/oriented_box.h"

namespace pilepick {

/// \brief Collision queries against the occupancy of the scene. Space the camera could not
/// see counts as occupied.
class OccupancyQuery {
public:
  virtual ~OccupancyQuery() = default;
  /// \brief True when a voxel inside `box` is occupied or unknown; voxels produced by the
  /// segment `ignore_segment` (>= 0) do not count, so the object being grasped is no obstacle.
  virtual bool blocked(const OrientedBox& box, int ignore_segment = -1) const = 0;
};

}  // namespace pilepick
