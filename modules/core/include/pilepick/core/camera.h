#pragma once
/// \file
/// \brief A pinhole depth camera: intrinsics, pose, working range and noise model.
#include <optional>

#include <Eigen/Geometry>

namespace pilepick {

/// \brief Depth noise of a structured-light / stereo sensor.
/// Axial sigma(z) = axial_a + axial_b (z - axial_z0)^2 (Nguyen et al., 2012, for the Kinect),
/// lateral jitter in pixels, and dropout of pixels on depth discontinuities.
struct DepthNoise {
  bool enabled = false;
  double axial_a = 0.0012;
  double axial_b = 0.0019;
  double axial_z0 = 0.4;
  double lateral_px = 0.8;
  double edge_threshold = 0.01;  ///< depth jump (m) to a 4-neighbour that makes a pixel an edge
  double edge_dropout = 0.5;     ///< probability that an edge pixel has no return
  unsigned seed = 0;
};

/// \brief Pinhole camera in OpenCV convention (x right, y down, z forward).
/// Pixel (u, v) sees the ray through camera point ((u - cx) / fx, (v - cy) / fy, 1).
struct CameraModel {
  int width = 640;
  int height = 480;
  double fx = 615, fy = 615, cx = 320, cy = 240;
  double near = 0.3, far = 1.5;  ///< valid Z-depth range in metres
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< world_T_camera
  DepthNoise noise;
};

/// \brief world_T_camera for a camera at `eye` looking at `target`, with `up` (world)
/// pointing to the top of the image. Throws std::invalid_argument when degenerate.
Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up = Eigen::Vector3d::UnitY());

/// \brief `camera` at another image size: the same horizontal field of view, square
/// pixels, the principal point at the image's centre; pose, range and noise kept.
CameraModel atImageSize(const CameraModel& camera, int width, int height);

/// \brief The pixel nearest where world point `world` projects, or nullopt when it lies
/// on or behind the camera's plane. The pixel may fall outside the image.
std::optional<Eigen::Vector2i> pixelOf(const CameraModel& camera, const Eigen::Vector3d& world);

template <typename T>
struct Image;

/// \brief Intrinsics of the camera that took an organized cloud (3-channel, camera frame,
/// NaN holes): least squares of u = fx x/z + cx and v = fy y/z + cy over its points. The
/// pose stays the identity. Throws std::invalid_argument when fewer than 100 points are finite
/// or the fit is degenerate.
CameraModel fitIntrinsics(const Image<float>& cloud);

}  // namespace pilepick
