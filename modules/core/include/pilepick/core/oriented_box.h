#pragma once
/// \file
/// \brief A box with a centre, edge lengths and an orientation: how segments, grasps and
/// the gripper's fingers describe a volume.
#include <Eigen/Geometry>

namespace pilepick {

/// \brief Box of edge lengths `size` along the axes of `rotation`, centred at `center`.
struct OrientedBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();

  /// \brief True when `p` lies inside or on the box.
  bool contains(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d local = rotation.conjugate() * (p - center);
    return (local.cwiseAbs() - 0.5 * size).maxCoeff() <= 1e-12;
  }
};

/// \brief True when two boxes overlap (the 15-axis separating-axis test of Gottschalk et
/// al., "OBBTree", 1996); touching faces count as overlap.
bool boxesOverlap(const OrientedBox& a, const OrientedBox& b);

}  // namespace pilepick
