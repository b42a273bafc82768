#pragma once
// A top-down grasp candidate: approach along world -z, closing along world x.
#include <Eigen/Geometry>

#include "pilepick/core/action.h"

namespace pilepick::testing {

inline GraspCandidate topDownGrasp(const Eigen::Vector3d& tip, double opening) {
  GraspCandidate g;
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitX();
  r.col(1) = -Eigen::Vector3d::UnitY();
  r.col(2) = -Eigen::Vector3d::UnitZ();
  g.pose.linear() = r;
  g.pose.translation() = tip;
  g.opening = opening;
  return g;
}

}  // namespace pilepick::testing
