#pragma once
// Internal to the planning module: where a lifted object goes, the one rule the planner
// plans the lift by and the validator checks it by (the validator's geometry is its own;
// what may be touched is the same rule, or the two would disagree by construction).
#include <algorithm>
#include <cmath>

#include "pilepick/core/oriented_box.h"

namespace pilepick::planning_detail {

// Where a held object goes on a lift that has moved it by `moved` from `at_grasp`: the
// slab over its footprint between its top then and its top now. The footprint is the box's
// two most level axes, turned about world z as they are.
inline OrientedBox liftSlab(const OrientedBox& at_grasp, const Eigen::Vector3d& moved) {
  const Eigen::Matrix3d r = at_grasp.rotation.toRotationMatrix();
  int up = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(r(2, k)) > std::abs(r(2, up))) up = k;
  const int a = (up + 1) % 3, b = (up + 2) % 3;
  const double reach_z = at_grasp.alignedHalfExtent().z();
  const double risen = std::max(0.0, moved.z());
  OrientedBox slab;
  slab.center = at_grasp.center + Eigen::Vector3d(moved.x(), moved.y(), reach_z + 0.5 * risen);
  slab.size = Eigen::Vector3d(at_grasp.size[a], at_grasp.size[b], risen);
  slab.rotation = Eigen::AngleAxisd(std::atan2(r(1, a), r(0, a)), Eigen::Vector3d::UnitZ());
  return slab;
}

}  // namespace pilepick::planning_detail
