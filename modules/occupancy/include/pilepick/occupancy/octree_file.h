#pragma once
/// \file
/// \brief Any OctoMap file (.bt, or .ot holding an OcTree or a ColorOcTree), whoever wrote
/// it, as the leaves a viewer draws: pruned inner nodes stay one block, never expanded to
/// the finest level.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pilepick/occupancy/occupancy_map.h"

namespace pilepick {

/// \brief One leaf of a tree, or one region no node covers: an axis-aligned box.
struct OctreeBlock {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  Eigen::Vector3f size = Eigen::Vector3f::Zero();  ///< edge lengths (m)
  std::array<std::uint8_t, 3> colour{255, 255, 255};  ///< a ColorOcTree's; white otherwise
};

/// \brief What a tree holds.
struct OctreeContents {
  std::string type;          ///< OcTree or ColorOcTree
  bool coloured = false;     ///< true for a ColorOcTree: occupied leaves carry colours
  double resolution = 0;     ///< finest voxel edge (m)
  std::size_t nodes = 0;     ///< nodes of the tree, inner ones included
  std::size_t leaves = 0;    ///< occupied and free leaves
  std::size_t occupied_voxels = 0;  ///< occupied space in finest voxels
  std::size_t free_voxels = 0;      ///< free space in finest voxels
  std::vector<OctreeBlock> occupied;  ///< occupied leaves
  /// Space inside `known` that no node covers, as the tree's own cells (absent children
  /// clipped to `known`); filled only when asked for.
  std::vector<OctreeBlock> unknown;
  Bounds3 known;     ///< box of all leaves
  Bounds3 occupied_bounds;  ///< box of the occupied leaves
};

/// \brief Reads `path` (format told by its first line, not its name). Throws
/// InputError(file, field, problem) on a missing, empty, truncated or corrupt file, a tree
/// type other than OcTree and ColorOcTree, and a tree with no occupied leaf.
OctreeContents readOctreeFile(const std::filesystem::path& path, bool with_unknown = false);

}  // namespace pilepick
