#pragma once
/// \file
/// \brief Binary PCD encoding of an organized cloud, as PCL's tools read it.
#include <cstdint>
#include <string>

#include <Eigen/Geometry>

#include "pilepick/core/image.h"

namespace pilepick {

/// \brief Encodes an organized cloud (3-channel xyz image, NaN where no return) as a
/// binary PCD v0.7 file with fields x y z rgb. `rgb` (3 channels, same size) may be
/// null, giving white points. `viewpoint` is the sensor pose in the cloud's frame.
std::string encodePcd(const Image<float>& xyz, const Image<std::uint8_t>* rgb,
                      const Eigen::Isometry3d& viewpoint = Eigen::Isometry3d::Identity());

}  // namespace pilepick
