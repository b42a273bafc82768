#include "voxel_grid.h"

#include <stdexcept>
#include <string>

namespace pilepick::occupancy_detail {
namespace {

// 3 bytes a voxel: 2^27 voxels are 400 MB, far more than a bin needs at 1 mm.
constexpr std::size_t kMaxVoxels = std::size_t{1} << 27;

struct Extent {
  std::array<int, 3> lo, n;
};

Extent extentOf(const Bounds3& bounds, double resolution) {
  if (!(resolution > 0) || !std::isfinite(resolution))
    throw std::invalid_argument("occupancy: resolution must be positive, got " + std::to_string(resolution));
  if (!bounds.min.allFinite() || !bounds.max.allFinite())
    throw std::invalid_argument("occupancy: bounds must be finite");
  Extent e;
  std::size_t total = 1;
  for (int a = 0; a < 3; ++a) {
    // First and last key whose voxel centre (k - origin + 0.5) * res lies in [min, max].
    const double first = std::ceil(bounds.min[a] / resolution - 0.5);
    const double last = std::floor(bounds.max[a] / resolution - 0.5);
    if (first < -kKeyOrigin || last > kKeyOrigin - 1)
      throw std::invalid_argument("occupancy: bounds exceed OctoMap's key range at this resolution");
    if (last < first)
      throw std::invalid_argument("occupancy: bounds hold no voxel centre on axis " + std::to_string(a));
    e.lo[a] = static_cast<int>(first) + kKeyOrigin;
    e.n[a] = static_cast<int>(last - first) + 1;
    total *= static_cast<std::size_t>(e.n[a]);
    if (total > kMaxVoxels)
      throw std::invalid_argument("occupancy: bounds hold more than 2^27 voxels at this resolution");
  }
  return e;
}

}  // namespace

std::size_t voxelCount(const Bounds3& bounds, double resolution) {
  const Extent e = extentOf(bounds, resolution);
  return static_cast<std::size_t>(e.n[0]) * e.n[1] * e.n[2];
}

VoxelGrid VoxelGrid::over(const Bounds3& bounds, double resolution) {
  const Extent e = extentOf(bounds, resolution);
  VoxelGrid g;
  g.resolution = resolution;
  g.bounds = bounds;
  g.lo = e.lo;
  g.n = e.n;
  const std::size_t count = static_cast<std::size_t>(e.n[0]) * e.n[1] * e.n[2];
  g.state.assign(count, VoxelState::Unknown);
  g.label.assign(count, 0);
  return g;
}

bool VoxelGrid::find(const Eigen::Vector3d& p, std::size_t& index_out) const {
  if (!p.allFinite()) return false;
  const double inverse = 1.0 / resolution;
  int i[3];
  for (int a = 0; a < 3; ++a) {
    // Clamp before the integer conversion so far-away points cannot overflow it.
    const double scaled = std::floor(inverse * p[a]) + kKeyOrigin - lo[a];
    if (scaled < 0 || scaled >= n[a]) return false;
    i[a] = static_cast<int>(scaled);
  }
  index_out = index(i[0], i[1], i[2]);
  return true;
}

void checkImages(const Image<float>& depth, const CameraModel& camera, const Image<std::uint16_t>* labels) {
  const auto size = [](int w, int h) { return std::to_string(w) + "x" + std::to_string(h); };
  if (camera.width <= 0 || camera.height <= 0 || !(camera.fx > 0) || !(camera.fy > 0))
    throw std::invalid_argument("occupancy: camera needs a positive image size and focal lengths");
  if (depth.width != camera.width || depth.height != camera.height || depth.channels != 1 ||
      depth.data.size() != depth.pixels())
    throw std::invalid_argument("occupancy: depth image is " + size(depth.width, depth.height) + " with " +
                                std::to_string(depth.channels) + " channel(s), camera expects " +
                                size(camera.width, camera.height) + " with 1");
  if (labels && !labels->empty() &&
      (labels->width != camera.width || labels->height != camera.height || labels->channels != 1 ||
       labels->data.size() != labels->pixels()))
    throw std::invalid_argument("occupancy: label image is " + size(labels->width, labels->height) + " with " +
                                std::to_string(labels->channels) + " channel(s), depth is " +
                                size(depth.width, depth.height) + " with 1");
}

}  // namespace pilepick::occupancy_detail
