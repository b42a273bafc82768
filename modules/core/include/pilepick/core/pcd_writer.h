#pragma once
/// \file
/// \brief Binary PCD encoding of an organized cloud, as PCL's tools read it.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "pilepick/core/image.h"

namespace pilepick {

/// \brief Encodes an organized cloud (3-channel xyz image, NaN where no return) as a
/// binary PCD v0.7 file with fields x y z rgb. `rgb` (3 channels, same size) may be
/// null, giving white points. `viewpoint` is the sensor pose in the cloud's frame.
std::string encodePcd(const Image<float>& xyz, const Image<std::uint8_t>* rgb,
                      const Eigen::Isometry3d& viewpoint = Eigen::Isometry3d::Identity());

/// \brief One point of a labelled cloud.
struct LabelledPoint {
  Eigen::Vector3f position;
  Eigen::Vector3f normal;
  std::uint8_t rgb[3] = {255, 255, 255};
  std::uint32_t label = 0;
};

/// \brief Encodes points as an unorganized binary PCD with fields
/// x y z rgb label normal_x normal_y normal_z (PCL's PointXYZRGBL with normals).
std::string encodeLabelledPcd(const std::vector<LabelledPoint>& points,
                              const Eigen::Isometry3d& viewpoint = Eigen::Isometry3d::Identity());

}  // namespace pilepick
