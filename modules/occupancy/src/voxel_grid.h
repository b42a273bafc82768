#pragma once
// Internal to the occupancy module: the dense voxel grid that stores an OccupancyMap, and
// the functions that fill it or turn it into OctoMap trees (one source file each).
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "pilepick/occupancy/occupancy_map.h"

namespace octomap {
class OcTree;
class ColorOcTree;
}  // namespace octomap

namespace pilepick::occupancy_detail {

/// OctoMap's tree_max_val: the key of the voxel [0, resolution) on every axis.
constexpr int kKeyOrigin = 32768;

/// OctoMap's coordToKey, computed the way OcTreeBaseImpl does, so a point lands in the
/// same voxel here as in the tree; far coordinates give a key outside [0, 65536).
inline int keyOf(double coordinate, double inverse_resolution) {
  const double scaled = inverse_resolution * coordinate;
  if (!(scaled > -1e9 && scaled < 1e9)) return -1;
  // floor without the libm call (no SSE4.1 in the baseline ISA): same result in this range.
  const int i = static_cast<int>(scaled);
  return i - (scaled < i) + kKeyOrigin;
}

/// States and labels of the voxels whose centres lie in `bounds`, x fastest, then y, z.
struct VoxelGrid {
  double resolution = 0;
  Bounds3 bounds;
  std::array<int, 3> lo{};  // OctoMap key of voxel 0 on each axis
  std::array<int, 3> n{};   // voxels on each axis
  std::vector<VoxelState> state;
  std::vector<std::uint16_t> label;  // segment + 1; 0 = none

  /// All-unknown grid; throws std::invalid_argument on empty, huge or non-finite bounds or
  /// a resolution that is not positive.
  static VoxelGrid over(const Bounds3& bounds, double resolution);

  std::size_t size() const { return state.size(); }
  std::size_t index(int ix, int iy, int iz) const {
    return (static_cast<std::size_t>(iz) * n[1] + iy) * n[0] + ix;
  }
  /// Centre of voxel i along `axis`.
  double centre(int axis, int i) const { return (lo[axis] + i - kKeyOrigin + 0.5) * resolution; }
  /// Index of the voxel holding p; false outside the grid.
  bool find(const Eigen::Vector3d& p, std::size_t& index_out) const;
  bool sameVoxels(const VoxelGrid& other) const {
    return resolution == other.resolution && lo == other.lo && n == other.n;
  }
};

/// Voxel count of VoxelGrid::over(bounds, resolution), with its checks, without allocating.
std::size_t voxelCount(const Bounds3& bounds, double resolution);

/// The projective update (projective_update.cpp).
VoxelGrid projectiveUpdate(const Image<float>& depth, const CameraModel& camera,
                           const Image<std::uint16_t>& labels, const Bounds3& bounds,
                           const OccupancyConfig& config);

/// The reference, plain OctoMap ray insertion (ray_insertion.cpp).
VoxelGrid rayInsertion(const Image<float>& depth, const CameraModel& camera, const Bounds3& bounds,
                       const OccupancyConfig& config);

/// True when a depth value is a return: finite and positive.
inline bool isReturn(float d) { return std::isfinite(d) && d > 0.f; }

/// The rays of a camera's pixels in the world frame: pixel (u, v) at Z-depth d sees
/// origin + d * (column[u] + row[v]) (the direction's camera z is 1).
struct PixelRays {
  Eigen::Vector3d origin;
  std::vector<Eigen::Vector3d> column, row;
  explicit PixelRays(const CameraModel& camera) : origin(camera.pose.translation()) {
    const Eigen::Matrix3d r = camera.pose.linear();
    column.resize(camera.width);
    row.resize(camera.height);
    for (int u = 0; u < camera.width; ++u) column[u] = r.col(0) * ((u - camera.cx) / camera.fx);
    for (int v = 0; v < camera.height; ++v) row[v] = r.col(1) * ((v - camera.cy) / camera.fy) + r.col(2);
  }
  Eigen::Vector3d direction(int u, int v) const { return column[u] + row[v]; }
  /// The world point of pixel (u, v) at depth d, rounded to float as octomap::point3d holds
  /// it. Both updates use it, so they bin exactly the same points.
  void point(int u, int v, float d, float out[3]) const {
    const Eigen::Vector3d w = origin + static_cast<double>(d) * direction(u, v);
    for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(w[i]);
  }
};

/// Checks that depth (and labels, unless empty) match the camera's image; throws
/// std::invalid_argument naming what is wrong.
void checkImages(const Image<float>& depth, const CameraModel& camera, const Image<std::uint16_t>* labels);

// octree_conversion.cpp
/// Pruned OcTree of the grid: occupied and free voxels as max-likelihood nodes.
std::unique_ptr<octomap::OcTree> toOcTree(const VoxelGrid& grid);
/// Pruned ColorOcTree of the grid, occupied voxels coloured by label.
std::unique_ptr<octomap::ColorOcTree> toColorOcTree(const VoxelGrid& grid);
/// Pruned OcTree whose occupied nodes are the grid's occupied and unknown voxels, but those
/// labelled `ignore_label` (segment + 1; 0: none ignored) and the unlabelled unknown ones
/// whose centres lie above `unseen_free_above`; nothing else is in it.
std::unique_ptr<octomap::OcTree> toObstacleTree(const VoxelGrid& grid, std::uint16_t ignore_label,
                                                double unseen_free_above);
/// States of the grid's voxels read from `tree` (absent = unknown); labels cleared.
void fillFromOcTree(const octomap::OcTree& tree, VoxelGrid& grid);
/// OctoMap's binary (.bt) and full (.ot) serialisations of a tree.
std::string binaryBytes(const octomap::OcTree& tree);
std::string fullBytes(const octomap::ColorOcTree& tree);

/// readBt's work (bt_reader.cpp).
VoxelGrid readBtFile(const std::filesystem::path& path, const Bounds3& bounds);

}  // namespace pilepick::occupancy_detail
