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

  /// \brief The box moved by `pose`: a box given in a frame, seen from the frame's parent.
  OrientedBox movedBy(const Eigen::Isometry3d& pose) const {
    return {pose * center, size, Eigen::Quaterniond(pose.linear()) * rotation};
  }

  /// \brief Half the edge lengths of the axis-aligned box around it.
  Eigen::Vector3d alignedHalfExtent() const { return rotation.normalized().toRotationMatrix().cwiseAbs() * (0.5 * size); }
};

/// \brief True when two boxes overlap (the 15-axis separating-axis test of Gottschalk et
/// al., "OBBTree", 1996); touching faces count as overlap.
bool boxesOverlap(const OrientedBox& a, const OrientedBox& b);

}  // namespace pilepick
