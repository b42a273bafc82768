#pragma once
/// \file
/// \brief Fusion: full masks + an organized cloud -> who owns which surface, 3D segments,
/// and the occlusion graph. The one call the perceive chain makes.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "pilepick/core/camera.h"
#include "pilepick/core/image.h"
#include "pilepick/core/instances.h"
#include "pilepick/core/occlusion_graph.h"
#include "pilepick/core/segments.h"
#include "pilepick/fusion/occlusion_builder.h"
#include "pilepick/fusion/segment_builder.h"
#include "pilepick/fusion/sized_parts.h"
#include "pilepick/fusion/surface_ownership.h"

namespace pilepick {

/// \brief Every threshold of fusion.
struct FusionConfig {
  OwnershipConfig ownership;
  /// Pixels beyond its full mask a learned mask may still own seen surface (mask_reach.h);
  /// 0: none.
  int mask_reach_px = 0;
  /// Metres above the support a pixel's point must lie for a mask's reach to take it.
  double mask_reach_clearance = 0.003;
  /// Where objects may be (world frame): a mask's reach takes no point outside it.
  std::optional<OrientedBox> objects_region;
  SizedPartsConfig parts;
  SegmentConfig segments;
  OcclusionConfig occlusion;
};

/// \brief What fusion makes of one view.
struct Fusion {
  Image<float> depth;           ///< the cloud's Z-depth, as fused (occupancy reads it too)
  Image<std::uint16_t> owners;  ///< segment index + 1 of the surface seen per pixel, 0 = none
  Segments segments;            ///< one per instance, same order; their full masks hold what they own
  OcclusionGraph graph;
};

/// \brief Fuses `instances` with an organized 3-channel camera-frame `cloud`. Throws
/// std::invalid_argument when the cloud is not organized or masks differ from it in size.
Fusion fuse(const Image<float>& cloud, const CameraModel& camera, const Instances& instances,
            const std::map<int, std::string>& class_names, const FusionConfig& config = {});

/// \brief The Z channel of an organized cloud: its depth image.
Image<float> depthOfCloud(const Image<float>& cloud);

}  // namespace pilepick
