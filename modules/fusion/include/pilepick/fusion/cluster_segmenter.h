#pragma once
/// \file
/// \brief The point-cloud baseline segmenter for users without a trained model: the
/// support plane by RANSAC, the points above it inside its hull, Euclidean clusters of
/// those -> one class-agnostic instance per cluster (visible mask = full mask).
#include <optional>

#include "pilepick/core/camera.h"
#include "pilepick/core/image.h"
#include "pilepick/core/instances.h"
#include "pilepick/core/oriented_box.h"

namespace pilepick {

/// \brief Thresholds of the cluster segmenter.
struct ClusterConfig {
  double plane_distance = 0.008;    ///< metres from the support plane that still count as the plane
  double min_height = 0.012;        ///< metres above the plane where objects begin
  double max_height = 0.5;          ///< metres above the plane where the search ends
  double cluster_tolerance = 0.012; ///< metres between points of one cluster
  int min_cluster_pixels = 400;     ///< smaller clusters are noise
  int stride = 2;                   ///< pixel step of the points clustered (full masks fill the rest)
  /// When set, only points inside this world-frame box count (a bin's interior); the
  /// support plane is then searched there too.
  std::optional<OrientedBox> region;
};

/// \brief Instances of class 0 ("object"), score 1, in order of decreasing size. `cloud` is
/// organized, 3-channel, camera frame; `camera.pose` maps it to the world for `region`.
Instances clusterInstances(const Image<float>& cloud, const CameraModel& camera, const ClusterConfig& config = {});

}  // namespace pilepick
