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
  /// Per class id, the size of its objects (their meshes' bounding box, any order). The
  /// smallest edge is the least such an object stands above what it rests on, however it
  /// lies; the two largest bound the full box's footprint, so a full mask that spreads over
  /// a neighbour cannot make the object larger than it is.
  std::map<int, Eigen::Vector3d> class_size;
  /// Slack on the footprint bound (m): a tilted object's footprint can exceed its edges.
  double size_slack = 0.01;
};

/// \brief Segments in instance order. `cloud` is 3-channel, camera frame, NaN = no return;
/// `owners` comes from assignSurfaces; `class_names` maps class ids to names (a missing
/// id gives "object").
Segments buildSegments(const Image<float>& cloud, const CameraModel& camera, const Instances& instances,
                       const Image<std::uint16_t>& owners, const std::map<int, std::string>& class_names,
                       const SegmentConfig& config = {});

}  // namespace pilepick
