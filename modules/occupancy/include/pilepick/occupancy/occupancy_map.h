#pragma once
/// \file
/// \brief The pile's occupancy from one depth image: which voxels of a box around the bin
/// are free, occupied (and by which segment) or unseen, exported as an OctoMap.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pilepick/core/camera.h"
#include "pilepick/core/image.h"
#include "pilepick/core/occupancy_query.h"

namespace pilepick {

/// \brief An axis-aligned box of the world frame (metres).
struct Bounds3 {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< lowest corner
  Eigen::Vector3d max = Eigen::Vector3d::Zero();  ///< highest corner
};

/// \brief How a map is computed.
struct OccupancyConfig {
  double resolution = 0.005;  ///< voxel edge (m)
  int threads = 0;            ///< threads of the projective update; 0: all cores
};

/// \brief What is known about one voxel.
enum class VoxelState : std::uint8_t { Unknown, Free, Occupied };

/// \brief Occupancy of the voxels inside `bounds`, on OctoMap's voxel grid (Hornung et al.,
/// "OctoMap: an efficient probabilistic 3D mapping framework based on octrees", 2013).
///
/// The map covers the voxels of OctoMap's key grid at its resolution whose centres lie in
/// the bounds. It is stored densely (one state and one label per voxel, 3 bytes); the
/// pruned OctoMap OcTree is built from it on first use (octreeSize(), writeBt()) and kept.
/// Labels are segment indices: an occupied voxel carries the segment seen in it, an unknown
/// voxel the segment whose surface hides it; -1 means none.
class OccupancyMap : public OccupancyQuery {
public:
  /// \brief Projective update from a depth image, visiting each voxel once instead of
  /// tracing each pixel's ray. Voxels holding an observed surface point are occupied
  /// (OctoMap's end-point rule) and take the label of their point nearest the voxel centre.
  /// Every other voxel is projected into the image: free when its centre is nearer than the
  /// depth of its pixel, or when the ray of some pixel of its footprint passes through it
  /// before reaching its surface (as OctoMap frees voxels half hidden by an edge); else
  /// unknown (behind the surface, outside the image, no return), labelled with the segment
  /// of the surface its centre's pixel sees.
  /// \param depth Z-depth (m) of `camera`'s image; NaN, infinite or <= 0 = no return.
  /// \param labels per pixel segment index + 1 (0 = none), same size as depth, or empty.
  /// Throws std::invalid_argument when depth or labels do not match the camera's image size,
  /// on bad bounds or resolution, or when the bounds hold no voxel or more than 2^27.
  /// The result does not depend on config.threads.
  static OccupancyMap fromDepth(const Image<float>& depth, const CameraModel& camera,
                                const Image<std::uint16_t>& labels, const Bounds3& bounds,
                                const OccupancyConfig& config = {});

  /// \brief The reference: plain octomap::OcTree::insertPointCloud of the image's points
  /// (world frame) from the camera origin, read back on the bounds' voxels; no labels.
  static OccupancyMap fromRayInsertion(const Image<float>& depth, const CameraModel& camera,
                                       const Bounds3& bounds, const OccupancyConfig& config = {});

  /// \brief Reads an OctoMap binary tree (.bt) on the voxels of `bounds` at the file's
  /// resolution; absent nodes are unknown, labels are -1. Throws InputError(file, field,
  /// problem) on a missing, empty, truncated or corrupt file.
  static OccupancyMap readBt(const std::filesystem::path& path, const Bounds3& bounds);

  /// \brief This map's states with the labels of `labelled`, a map of the same voxels: how
  /// a map read from a .bt, which keeps no labels, gets them back from a recomputation
  /// without taking its states (a camera pose rounded in a file moves surfaces that lie on
  /// voxel boundaries, the floor of an upright bin, into the next voxel). Free voxels stay
  /// unlabelled. Throws std::invalid_argument unless both cover the same voxels.
  OccupancyMap withLabelsOf(const OccupancyMap& labelled) const;

  OccupancyMap(const OccupancyMap& other);  ///< \brief Deep copy (the OcTree is rebuilt on use).
  OccupancyMap(OccupancyMap&&) noexcept;    ///< \brief Takes the other's storage.
  OccupancyMap& operator=(const OccupancyMap& other);  ///< \brief Deep copy.
  OccupancyMap& operator=(OccupancyMap&&) noexcept;     ///< \brief Takes the other's storage.
  ~OccupancyMap() override;                             ///< \brief Frees the grid and tree.

  /// \brief State of the voxel holding `p`; Unknown outside the map's voxels.
  VoxelState state(const Eigen::Vector3d& p) const;

  /// \brief Segment of the voxel holding `p` (occupied: seen there; unknown: hiding it);
  /// -1 when free, unlabelled or outside the map.
  int label(const Eigen::Vector3d& p) const;

  /// \brief True when a voxel of the map whose centre lies in `box` is occupied or unknown
  /// and not labelled `ignore_segment` (its own unseen inside does not block grasping a
  /// segment). Space outside the bounds is not the pile and counts as free.
  bool blocked(const OrientedBox& box, int ignore_segment = -1) const override;

  /// \brief The segments labelling the voxels `blocked` counts in `box`, ascending
  /// (unlabelled ones, the bin's and the floor's, are left out).
  std::vector<int> occupants(const OrientedBox& box, int ignore_segment = -1) const override;

  /// \brief Number of voxels in each state.
  struct Counts {
    std::size_t occupied = 0;  ///< \brief voxels holding a surface
    std::size_t free = 0;      ///< \brief voxels seen through
    std::size_t unknown = 0;   ///< \brief voxels not seen
  };

  /// \brief Number of voxels in each state, over the map's voxels.
  Counts counts() const;

  /// \brief Number of voxels of the map.
  std::size_t voxels() const;

  /// \brief Fraction of voxels on which `a` and `b` give the same state. Throws
  /// std::invalid_argument unless both cover the same voxels at the same resolution.
  static double agreement(const OccupancyMap& a, const OccupancyMap& b);

  /// \brief Voxel edge (m).
  double resolution() const;

  /// \brief The box whose voxel centres the map covers.
  const Bounds3& bounds() const;

  /// \brief Node count of the map as a pruned OctoMap OcTree, building that tree (once).
  std::size_t octreeSize() const;

  /// \brief Writes the map as an OctoMap binary tree (.bt): occupied and free voxels as
  /// nodes, unknown ones absent. Atomic; throws std::runtime_error when writing fails.
  void writeBt(const std::filesystem::path& path) const;

  /// \brief Writes the map as a ColorOcTree (.ot, octovis opens it): occupied voxels
  /// coloured by label with a fixed 12-colour palette (segment s gets colour s mod 12:
  /// red, blue, green, orange, purple, cyan, yellow, pink, brown, lime, navy, teal),
  /// unlabelled occupied voxels grey, free voxels white, unknown absent. Atomic.
  void writeOt(const std::filesystem::path& path) const;

  /// \brief blocked(), but unknown voxels that no segment hides (the space outside the
  /// camera's image) count as free when their centres lie above `unseen_free_above` (world
  /// z): above a bin's walls nothing hides them, so only the image's edge left them unseen.
  bool blockedBelow(const OrientedBox& box, int ignore_segment, double unseen_free_above) const;

  /// \brief The map as a collision checker wants it, as the bytes of an OctoMap binary tree:
  /// every occupied or unknown voxel not labelled `ignore_segment` is an occupied node,
  /// everything else absent (unlabelled unknown voxels above `unseen_free_above` too, as in
  /// blockedBelow). Unknown space must block a robot, and OctoMap trees (and FCL's octree
  /// over them) treat absent space as free, so the unknown is written as occupied.
  std::string obstacleTreeBytes(int ignore_segment = -1,
                                double unseen_free_above = std::numeric_limits<double>::infinity()) const;

private:
  struct Impl;
  explicit OccupancyMap(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace pilepick
