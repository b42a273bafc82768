#pragma once
/// \file
/// \brief Recorded RGB-D the way sensors store it, turned into the organized cloud every
/// stage reads: 16-bit depth images with intrinsics, and unorganized clouds projected into
/// a camera's image.
#include <cstddef>
#include <cstdint>

#include "pilepick/core/camera.h"
#include "pilepick/core/image.h"

namespace pilepick {

/// \brief The organized cloud (camera frame, metres, NaN where the value is 0) of a 16-bit
/// depth image whose values are Z-depth in units of `metres_per_unit`. Throws
/// std::invalid_argument when the image is not camera-sized or not single-channel, or the
/// scale is not positive.
Image<float> cloudFromDepth(const Image<std::uint16_t>& depth, double metres_per_unit, const CameraModel& camera);

/// \brief An unorganized cloud as the camera sees it.
struct ProjectedCloud {
  Image<float> cloud;         ///< camera-sized, 3 channels, NaN where no point falls
  Image<std::uint8_t> rgb;    ///< camera-sized, the colour of the point kept; empty without colours
  std::size_t kept = 0;       ///< points that own a pixel
  std::size_t outside = 0;    ///< behind the camera or outside the image
  std::size_t hidden = 0;     ///< fell on a pixel a nearer point owns
};

/// \brief Projects the finite points of `points` (any width x height, 3 channels, camera
/// frame) into the camera's image: each pixel keeps the nearest point that falls on it;
/// a pixel without one stays NaN. `rgb` (3 channels, one per point) may be empty.
ProjectedCloud projectCloud(const Image<float>& points, const Image<std::uint8_t>& rgb, const CameraModel& camera);

/// \brief The colour of each point of `cloud` (organized, in `depth_camera`'s frame) as the
/// colour camera saw it: the point carried into `colour_camera`'s frame by the two cameras'
/// world poses, projected with its intrinsics, the nearest pixel's colour taken; black where
/// the point falls outside the colour image or there is no point. Throws
/// std::invalid_argument when `rgb` is not 3 channels of `colour_camera`'s size.
Image<std::uint8_t> registerColour(const Image<float>& cloud, const CameraModel& depth_camera,
                                   const Image<std::uint8_t>& rgb, const CameraModel& colour_camera);

}  // namespace pilepick
