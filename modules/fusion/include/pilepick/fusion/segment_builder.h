#pragma once
/// \file
/// \brief From an owner map and an organized cloud to one 3D segment per instance.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "pilepick/core/camera.h"
#include "pilepick/core/image.h"
#include "pilepick/core/instances.h"
#include "pilepick/core/segments.h"

namespace pilepick {

/// \brief How segments are cleaned and their hidden extent estimated.
struct SegmentConfig {
  /// Statistical outlier removal on the organized neighbourhood: a point whose mean
  /// distance to its image neighbours of the same owner exceeds the segment's mean by
  /// this many standard deviations goes (PCL's StatisticalOutlierRemoval criterion).
  double outlier_std = 2.5;
  int neighbour_step = 2;  ///< pixels to the neighbours used for outliers and normals
  /// World height of what objects rest on (the bin floor); the full box reaches down to
  /// it. Unset: the full box reaches down to the lowest visible point.
  std::optional<double> support_height;
  /// Per class id, the least height an object of that class stands above what it rests on
  /// (its mesh's smallest extent), however it lies.
  std::map<int, double> min_height;
};

/// \brief Segments in instance order. `cloud` is 3-channel, camera frame, NaN = no return;
/// `owners` comes from assignSurfaces; `class_names` maps class ids to names (a missing
/// id gives "object").
Segments buildSegments(const Image<float>& cloud, const CameraModel& camera, const Instances& instances,
                       const Image<std::uint16_t>& owners, const std::map<int, std::string>& class_names,
                       const SegmentConfig& config = {});

}  // namespace pilepick
