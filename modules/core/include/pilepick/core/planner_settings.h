#pragma once
/// \file
/// \brief How motions are planned (configs/planner.yaml): the planner, its limits, the
/// safety margin and where the robot starts and drops what it picked.
#include <cstdint>
#include <string>

#include <Eigen/Geometry>

namespace pilepick {

/// \brief Settings of the motion planner. Poses are world_T_tcp.
struct PlannerSettings {
  std::string planner = "RRTConnect";  ///< any geometric planner OMPL ships, by its class name
  double time_limit = 1.0;             ///< s per free motion
  double padding = 0.004;              ///< added to every side of the robot's boxes in free motions (m)
  /// Padding on the straight approach, the lift and the sweep, which end in contact or
  /// a few millimetres from the floor (grasp estimation keeps fingertips 3 mm above it).
  double contact_padding = 0.001;
  /// Longest unchecked step of any point of the robot (m) on straight contact motions; free
  /// motions are checked every 2 x padding when that is longer, as the padding covers the gap.
  double check_resolution = 0.002;
  std::uint32_t seed = 1;              ///< the sampling planner's random seed
  double lift_height = 0.25;           ///< fingertips at least this high (world z; the bin floor is z = 0) after a lift or a sweep (m)
  double linear_speed = 0.25;          ///< m/s in free motions, for the waypoints' times
  double angular_speed = 1.0;          ///< rad/s in free motions
  double contact_speed = 0.05;         ///< m/s on approaches, lifts and sweeps
  bool simplify = true;                ///< shorten planned motions (shortcuts between waypoints)
  bool straight_first = true;          ///< try the straight line before sampling
  int grasp_candidates = 5;            ///< feasible grasp candidates tried, best first, before giving up
  /// The pose the robot starts from and returns to, above the bin.
  Eigen::Isometry3d home = Eigen::Translation3d(0, 0, 0.45) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  /// Where a grasped object is released, beside the bin.
  Eigen::Isometry3d drop_off = Eigen::Translation3d(0.35, 0, 0.30) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
};

}  // namespace pilepick
