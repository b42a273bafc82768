// The reference the projective update is measured against: OctoMap's own scan insertion,
// one ray per pixel from the camera origin, as a user of the library would call it.
#include <octomap/OcTree.h>

#include "voxel_grid.h"

namespace pilepick::occupancy_detail {

VoxelGrid rayInsertion(const Image<float>& depth, const CameraModel& camera, const Bounds3& bounds,
                       const OccupancyConfig& config) {
  checkImages(depth, camera, nullptr);
  VoxelGrid g = VoxelGrid::over(bounds, config.resolution);

  const PixelRays rays(camera);
  octomap::Pointcloud cloud;
  cloud.reserve(depth.pixels());
  for (int v = 0; v < depth.height; ++v)
    for (int u = 0; u < depth.width; ++u) {
      const float z = depth.at(u, v);
      if (!isReturn(z)) continue;
      float p[3];
      rays.point(u, v, z, p);
      cloud.push_back(p[0], p[1], p[2]);
    }

  octomap::OcTree tree(config.resolution);
  const Eigen::Vector3d origin = camera.pose.translation();
  // Defaults: no range limit, inner nodes updated as it goes, no discretisation.
  tree.insertPointCloud(cloud, octomap::point3d(static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                                                static_cast<float>(origin.z())));
  fillFromOcTree(tree, g);
  return g;
}

}  // namespace pilepick::occupancy_detail
