#include "pilepick/occupancy/occupancy_map.h"

#include <algorithm>
#include <limits>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include "pilepick/core/atomic_file.h"
#include "voxel_grid.h"

namespace pilepick {

using occupancy_detail::VoxelGrid;

struct OccupancyMap::Impl {
  VoxelGrid grid;
  // The OcTree form, built from the grid on first use; call_once makes that safe from
  // concurrent const calls.
  mutable std::once_flag tree_once;
  mutable std::unique_ptr<octomap::OcTree> tree;

  explicit Impl(VoxelGrid g) : grid(std::move(g)) {}
  const octomap::OcTree& octree() const {
    std::call_once(tree_once, [this] { tree = occupancy_detail::toOcTree(grid); });
    return *tree;
  }
};

OccupancyMap::OccupancyMap(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OccupancyMap::OccupancyMap(const OccupancyMap& other) : impl_(std::make_unique<Impl>(other.impl_->grid)) {}
OccupancyMap::OccupancyMap(OccupancyMap&&) noexcept = default;
OccupancyMap& OccupancyMap::operator=(const OccupancyMap& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(other.impl_->grid);
  return *this;
}
OccupancyMap& OccupancyMap::operator=(OccupancyMap&&) noexcept = default;
OccupancyMap::~OccupancyMap() = default;

OccupancyMap OccupancyMap::fromDepth(const Image<float>& depth, const CameraModel& camera,
                                     const Image<std::uint16_t>& labels, const Bounds3& bounds,
                                     const OccupancyConfig& config) {
  return OccupancyMap(
      std::make_unique<Impl>(occupancy_detail::projectiveUpdate(depth, camera, labels, bounds, config)));
}

OccupancyMap OccupancyMap::fromRayInsertion(const Image<float>& depth, const CameraModel& camera,
                                            const Bounds3& bounds, const OccupancyConfig& config) {
  return OccupancyMap(std::make_unique<Impl>(occupancy_detail::rayInsertion(depth, camera, bounds, config)));
}

OccupancyMap OccupancyMap::readBt(const std::filesystem::path& path, const Bounds3& bounds) {
  return OccupancyMap(std::make_unique<Impl>(occupancy_detail::readBtFile(path, bounds)));
}

OccupancyMap OccupancyMap::withLabelsOf(const OccupancyMap& labelled) const {
  const VoxelGrid& from = labelled.impl_->grid;
  VoxelGrid g = impl_->grid;
  if (!g.sameVoxels(from)) throw std::invalid_argument("occupancy: labels from a map of other voxels");
  for (std::size_t i = 0; i < g.size(); ++i) g.label[i] = g.state[i] == VoxelState::Free ? 0 : from.label[i];
  return OccupancyMap(std::make_unique<Impl>(std::move(g)));
}

VoxelState OccupancyMap::state(const Eigen::Vector3d& p) const {
  std::size_t i;
  return impl_->grid.find(p, i) ? impl_->grid.state[i] : VoxelState::Unknown;
}

int OccupancyMap::label(const Eigen::Vector3d& p) const {
  std::size_t i;
  if (!impl_->grid.find(p, i) || impl_->grid.state[i] == VoxelState::Free) return -1;
  return static_cast<int>(impl_->grid.label[i]) - 1;
}

namespace {

// Calls f(voxel index) for every voxel not free and not labelled `ignore_segment` whose
// centre lies in `box`, until f returns false; unlabelled unknown voxels whose centres lie
// above `unseen_free_above` do not count.
template <class F>
void forEachObstacle(const VoxelGrid& g, const OrientedBox& box, int ignore_segment, F&& f,
                     double unseen_free_above = std::numeric_limits<double>::infinity()) {
  const Eigen::Matrix3d r = box.rotation.normalized().toRotationMatrix();
  const Eigen::Vector3d half = 0.5 * box.size;
  const Eigen::Vector3d reach = r.cwiseAbs() * half;  // half extent of the box's world AABB
  // Voxel index range whose centres can lie in that AABB, clipped to the grid.
  int first[3], last[3];
  for (int a = 0; a < 3; ++a) {
    const double lo = (box.center[a] - reach[a]) / g.resolution - 0.5 + occupancy_detail::kKeyOrigin - g.lo[a];
    const double hi = (box.center[a] + reach[a]) / g.resolution - 0.5 + occupancy_detail::kKeyOrigin - g.lo[a];
    first[a] = static_cast<int>(std::max(0.0, std::ceil(lo - 1e-9)));
    last[a] = static_cast<int>(std::min<double>(g.n[a] - 1, std::floor(hi + 1e-9)));
    if (first[a] > last[a]) return;
  }
  // Labels are stored + 1; a negative ignore_segment matches no stored label.
  const int ignored = ignore_segment >= 0 ? ignore_segment + 1 : -1;
  const Eigen::Matrix3d rt = r.transpose();
  for (int iz = first[2]; iz <= last[2]; ++iz)
    for (int iy = first[1]; iy <= last[1]; ++iy)
      for (int ix = first[0]; ix <= last[0]; ++ix) {
        const std::size_t i = g.index(ix, iy, iz);
        if (g.state[i] == VoxelState::Free || g.label[i] == ignored) continue;
        const Eigen::Vector3d c(g.centre(0, ix), g.centre(1, iy), g.centre(2, iz));
        if (g.label[i] == 0 && g.state[i] == VoxelState::Unknown && c.z() > unseen_free_above) continue;
        const Eigen::Vector3d local = rt * (c - box.center);
        if ((local.cwiseAbs() - half).maxCoeff() <= 1e-12 && !f(i)) return;  // OrientedBox::contains
      }
}

}  // namespace

bool OccupancyMap::blocked(const OrientedBox& box, int ignore_segment) const {
  bool any = false;
  forEachObstacle(impl_->grid, box, ignore_segment, [&](std::size_t) {
    any = true;
    return false;
  });
  return any;
}

bool OccupancyMap::blockedBelow(const OrientedBox& box, int ignore_segment, double unseen_free_above) const {
  bool any = false;
  forEachObstacle(
      impl_->grid, box, ignore_segment,
      [&](std::size_t) {
        any = true;
        return false;
      },
      unseen_free_above);
  return any;
}

std::vector<int> OccupancyMap::occupants(const OrientedBox& box, int ignore_segment) const {
  std::vector<int> out;
  forEachObstacle(impl_->grid, box, ignore_segment, [&](std::size_t i) {
    if (impl_->grid.label[i]) out.push_back(static_cast<int>(impl_->grid.label[i]) - 1);
    return true;
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

OccupancyMap::Counts OccupancyMap::counts() const {
  Counts c;
  for (VoxelState s : impl_->grid.state) {
    if (s == VoxelState::Occupied) ++c.occupied;
    else if (s == VoxelState::Free) ++c.free;
    else ++c.unknown;
  }
  return c;
}

std::size_t OccupancyMap::voxels() const { return impl_->grid.size(); }

double OccupancyMap::agreement(const OccupancyMap& a, const OccupancyMap& b) {
  const VoxelGrid &ga = a.impl_->grid, &gb = b.impl_->grid;
  if (!ga.sameVoxels(gb))
    throw std::invalid_argument("occupancy: agreement needs two maps over the same voxels and resolution");
  std::size_t same = 0;
  for (std::size_t i = 0; i < ga.size(); ++i) same += ga.state[i] == gb.state[i];
  return static_cast<double>(same) / static_cast<double>(ga.size());
}

double OccupancyMap::resolution() const { return impl_->grid.resolution; }
const Bounds3& OccupancyMap::bounds() const { return impl_->grid.bounds; }
std::size_t OccupancyMap::octreeSize() const { return impl_->octree().size(); }

void OccupancyMap::writeBt(const std::filesystem::path& path) const {
  writeFileAtomically(path, occupancy_detail::binaryBytes(impl_->octree()));
}

void OccupancyMap::writeOt(const std::filesystem::path& path) const {
  writeFileAtomically(path, occupancy_detail::fullBytes(*occupancy_detail::toColorOcTree(impl_->grid)));
}

std::string OccupancyMap::obstacleTreeBytes(int ignore_segment, double unseen_free_above) const {
  const auto ignore = static_cast<std::uint16_t>(ignore_segment >= 0 ? ignore_segment + 1 : 0);
  return occupancy_detail::binaryBytes(*occupancy_detail::toObstacleTree(impl_->grid, ignore, unseen_free_above));
}

}  // namespace pilepick
