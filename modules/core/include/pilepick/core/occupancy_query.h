#pragma once
/// \file
/// \brief What the decision-maker and the planner ask of the pile's occupancy, without
/// depending on how it is stored.
#include <vector>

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
  /// \brief The segments whose occupied voxels, or the unknown space they hide, lie inside
  /// `box`, ascending; `ignore_segment` as for blocked. What stands in a gripper's way.
  virtual std::vector<int> occupants(const OrientedBox& box, int ignore_segment = -1) const = 0;
};

}  // namespace pilepick
