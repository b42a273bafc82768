#pragma once
/// \file
/// \brief The plane a recorded pile stands on (the bin's floor or the table), and the
/// camera's world pose it gives when the recording has none: "up" is the plane's normal,
/// the floor is z = 0.
#include <cstddef>

#include <Eigen/Geometry>

#include "pilepick/core/image.h"

namespace pilepick {

/// \brief Thresholds of the estimate.
struct SupportPlaneParams {
  double inlier_distance = 0.01;  ///< a point this close to a plane lies on it (m)
  int iterations = 300;           ///< plane hypotheses tried
  std::size_t max_samples = 20000;  ///< points the hypotheses are scored on, spread over the cloud
  double min_inlier_share = 0.1;  ///< of those points, on the plane for it to count
};

/// \brief The estimate.
struct SupportPlane {
  bool found = false;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< camera frame, unit, towards the camera
  double offset = 0;               ///< normal . p + offset = 0 on the plane (m)
  std::size_t inliers = 0;         ///< of the scored points
  std::size_t scored = 0;          ///< points scored
  double residual = 0;             ///< RMS distance of the inliers to the plane (m)
  /// \brief world_T_camera: world z along the normal, the origin at the inliers' centroid,
  /// world x along the camera's x axis laid onto the plane.
  Eigen::Isometry3d world_T_camera = Eigen::Isometry3d::Identity();
};

/// \brief The plane holding the most points of `cloud` (3 channels, camera frame, NaN
/// holes), by PCL's RANSAC over sampled points and a least-squares refit of its inliers. Not found when fewer than 100 points are finite or no
/// plane holds min_inlier_share of them.
SupportPlane estimateSupportPlane(const Image<float>& cloud, const SupportPlaneParams& params = {});

}  // namespace pilepick
