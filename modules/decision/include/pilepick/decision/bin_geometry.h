#pragma once
/// \file
/// \brief The bin as the decision-maker needs it: an open box whose floor and inner walls
/// bound where grasps and sweeps may go. (scene::Bin converts to it field by field; the
/// decision module depends on core only.)
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "pilepick/core/oriented_box.h"

namespace pilepick {

/// \brief An open box: origin at the centre of its inner floor, z up, inner walls along x and y.
struct BinGeometry {
  Eigen::Vector2d inner_size{0.40, 0.30};                  ///< inner floor, x by y (m)
  double wall_height = 0.15;                               ///< above the floor (m)
  double wall_thickness = 0.01;                            ///< (m)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< world_T_bin

  /// \brief A world point in the bin frame.
  Eigen::Vector3d toBin(const Eigen::Vector3d& world) const { return pose.inverse() * world; }
  /// \brief A bin-frame point in the world frame.
  Eigen::Vector3d toWorld(const Eigen::Vector3d& local) const { return pose * local; }

  /// \brief True when the bin-frame point (x, y) lies at least `margin` inside every inner wall.
  bool insideInner(const Eigen::Vector2d& xy, double margin = 0) const {
    return std::abs(xy.x()) <= 0.5 * inner_size.x() - margin + 1e-12 &&
           std::abs(xy.y()) <= 0.5 * inner_size.y() - margin + 1e-12;
  }

  /// \brief Why a world box collides with the bin: "below the bin floor", "hits the bin wall",
  /// or empty when it is clear. A box is clear when it lies above the floor and either over
  /// the inner floor or entirely above the walls (conservative: its corners are tested).
  std::string collision(const OrientedBox& world_box) const {
    bool inside = true, above_walls = true;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d half = 0.5 * world_box.size;
      const Eigen::Vector3d local(i & 1 ? half.x() : -half.x(), i & 2 ? half.y() : -half.y(),
                                  i & 4 ? half.z() : -half.z());
      const Eigen::Vector3d p = toBin(world_box.center + world_box.rotation * local);
      if (p.z() < -1e-9) return "below the bin floor";
      inside = inside && insideInner(p.head<2>());
      above_walls = above_walls && p.z() >= wall_height;
    }
    return inside || above_walls ? "" : "hits the bin wall";
  }
};

}  // namespace pilepick
