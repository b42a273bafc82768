// Reading .bt files into the grid of an OccupancyMap; the file is checked (octree_format.h)
// before octomap::OcTree reads it.
#include <sstream>
#include <stdexcept>

#include <octomap/OcTree.h>

#include "octree_format.h"
#include "pilepick/core/error.h"
#include "voxel_grid.h"

namespace pilepick::occupancy_detail {

VoxelGrid readBtFile(const std::filesystem::path& path, const Bounds3& bounds) {
  const std::string file = path.string();
  const std::string bytes = readOctreeBytes(file);
  const OctreeHeader h = checkOctreeBytes(file, bytes);
  if (!h.binary) throw InputError(file, "", "an OctoMap full tree (.ot); an OccupancyMap reads binary trees (.bt)");

  // The bounds are the caller's; only a resolution too fine for them is the file's fault.
  if (!bounds.min.allFinite() || !bounds.max.allFinite() || (bounds.min.array() > bounds.max.array()).any())
    throw std::invalid_argument("occupancy: bounds must be finite with min <= max");
  try {
    voxelCount(bounds, h.res);
  } catch (const std::invalid_argument& e) {
    throw InputError(file, "res", std::to_string(h.res) + " does not fit the bounds: " + e.what());
  }

  // The data section alone: the header is parsed already, and the library's readBinary
  // would print its debug output.
  octomap::OcTree tree(h.res);
  std::istringstream stream(bytes, std::ios::binary);
  stream.seekg(static_cast<std::streamoff>(h.data));
  if (h.size > 0) tree.readBinaryData(stream);
  if (!stream || static_cast<long long>(tree.size()) != h.size)
    throw InputError(file, "data", "OctoMap cannot read the tree");
  VoxelGrid g = VoxelGrid::over(bounds, h.res);
  fillFromOcTree(tree, g);
  return g;
}

}  // namespace pilepick::occupancy_detail
