#include "pilepick/fusion/fusion.h"

#include <stdexcept>
#include <string>

#include "pilepick/fusion/mask_reach.h"

namespace pilepick {

Image<float> depthOfCloud(const Image<float>& cloud) {
  Image<float> depth(cloud.width, cloud.height, 1, 0.f);
  for (std::size_t p = 0; p < depth.pixels(); ++p) depth.data[p] = cloud.data[3 * p + 2];
  return depth;
}

Fusion fuse(const Image<float>& cloud, const CameraModel& camera, const Instances& instances,
            const std::map<int, std::string>& class_names, const FusionConfig& config) {
  if (cloud.channels != 3 || cloud.height < 2 || cloud.width < 2)
    throw std::invalid_argument("the cloud is not organized (" + std::to_string(cloud.width) + "x" +
                                std::to_string(cloud.height) + "): masks need one point per pixel");
  Fusion out;
  out.depth = depthOfCloud(cloud);
  const bool reach = config.mask_reach_px > 0;
  if (reach) {  // each mask claims a ring beyond its edge, and none the floor or the walls
    const Mask claimable = claimableSurface(cloud, camera, config.segments.support_height, config.objects_region,
                                            config.mask_reach_clearance);
    out.owners = assignSurfaces(out.depth, reachingMasks(instances, config.mask_reach_px, claimable), config.ownership);
  } else {
    out.owners = assignSurfaces(out.depth, instances, config.ownership);
  }
  dropOversizedParts(out.owners, cloud, instances, config.segments.class_size, config.parts);
  const Instances reached = reach ? withOwnedSurfaces(instances, out.owners) : Instances();
  const Instances& masks = reach ? reached : instances;
  out.segments = buildSegments(cloud, camera, masks, out.owners, class_names, config.segments);
  out.graph = buildOcclusionGraph(out.depth, masks, out.owners, config.occlusion);
  return out;
}

}  // namespace pilepick
