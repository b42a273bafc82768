#include "pilepick/occupancy/octree_file.h"

#include <memory>
#include <type_traits>
#include <sstream>

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include "octree_format.h"
#include "pilepick/core/error.h"

namespace pilepick {
namespace {

using occupancy_detail::kTreeDepth;

void extend(Bounds3& b, bool& first, const Eigen::Vector3f& centre, float half) {
  const Eigen::Vector3d lo = (centre.array() - half).cast<double>();
  const Eigen::Vector3d hi = (centre.array() + half).cast<double>();
  if (first) {
    b.min = lo;
    b.max = hi;
    first = false;
  } else {
    b.min = b.min.cwiseMin(lo);
    b.max = b.max.cwiseMax(hi);
  }
}

// Absent children of the tree's inner nodes are the space no node covers: walked from the
// root with each cell's centre and edge, clipped to `known`.
template <typename Tree>
void collectUnknown(const Tree& tree, const typename Tree::NodeType* node, const Eigen::Vector3d& centre,
                    double edge, int depth, const Bounds3& known, double res, std::vector<OctreeBlock>& out) {
  if (depth >= kTreeDepth || !tree.nodeHasChildren(node)) return;
  const double quarter = 0.25 * edge;
  for (unsigned i = 0; i < 8; ++i) {
    const Eigen::Vector3d c = centre + Eigen::Vector3d((i & 1) ? quarter : -quarter, (i & 2) ? quarter : -quarter,
                                                       (i & 4) ? quarter : -quarter);
    const Eigen::Vector3d lo = (c.array() - quarter).matrix().cwiseMax(known.min);
    const Eigen::Vector3d hi = (c.array() + quarter).matrix().cwiseMin(known.max);
    if (((hi - lo).array() < 0.5 * res).any()) continue;  // outside what the tree knows
    if (tree.nodeChildExists(node, i)) {
      collectUnknown(tree, tree.getNodeChild(node, i), c, 0.5 * edge, depth + 1, known, res, out);
      continue;
    }
    OctreeBlock b;
    b.centre = (0.5 * (lo + hi)).cast<float>();
    b.size = (hi - lo).cast<float>();
    out.push_back(b);
  }
}

template <typename Tree>
void collect(const Tree& tree, bool with_unknown, OctreeContents& c) {
  const double res = tree.getResolution();
  bool first_known = true, first_occupied = true;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const auto p = it.getCoordinate();
    const Eigen::Vector3f centre(p.x(), p.y(), p.z());
    const float edge = static_cast<float>(it.getSize());
    const std::size_t voxels = std::size_t{1} << (3 * (kTreeDepth - it.getDepth()));
    ++c.leaves;
    extend(c.known, first_known, centre, 0.5f * edge);
    if (!tree.isNodeOccupied(*it)) {
      c.free_voxels += voxels;
      continue;
    }
    c.occupied_voxels += voxels;
    extend(c.occupied_bounds, first_occupied, centre, 0.5f * edge);
    OctreeBlock b;
    b.centre = centre;
    b.size = Eigen::Vector3f::Constant(edge);
    if constexpr (std::is_same_v<Tree, octomap::ColorOcTree>) {
      const octomap::ColorOcTreeNode::Color colour = it->getColor();
      b.colour = {colour.r, colour.g, colour.b};
    }
    c.occupied.push_back(b);
  }
  // Leaf faces lie on the voxel grid; the float coordinates OctoMap gives miss it by a
  // little, which would clip slivers off the unknown cells.
  for (Bounds3* b : {&c.known, &c.occupied_bounds}) {
    b->min = (b->min / res).array().round() * res;
    b->max = (b->max / res).array().round() * res;
  }
  if (with_unknown && tree.getRoot())
    collectUnknown(tree, tree.getRoot(), Eigen::Vector3d::Zero(), res * (1 << kTreeDepth), 0, c.known, res, c.unknown);
}

}  // namespace

OctreeContents readOctreeFile(const std::filesystem::path& path, bool with_unknown) {
  const std::string file = path.string();
  const std::string bytes = occupancy_detail::readOctreeBytes(file);
  const occupancy_detail::OctreeHeader h = occupancy_detail::checkOctreeBytes(file, bytes);
  if (h.size == 0) throw InputError(file, "size", "the tree is empty: nothing to draw");

  OctreeContents c;
  c.type = h.id;
  c.coloured = h.id == "ColorOcTree";
  c.resolution = h.res;
  c.nodes = static_cast<std::size_t>(h.size);
  // The data section alone: the header is parsed already, and the library's own readers
  // would print debug output and trust the header again.
  std::istringstream stream(bytes, std::ios::binary);
  stream.seekg(static_cast<std::streamoff>(h.data));
  const auto read = [&](auto& tree) {
    if (h.binary)
      tree.readBinaryData(stream);
    else
      tree.readData(stream);
    if (!stream || static_cast<long long>(tree.size()) != h.size)
      throw InputError(file, "data", "OctoMap cannot read the tree");
    collect(tree, with_unknown, c);
  };
  if (c.coloured) {
    octomap::ColorOcTree tree(h.res);
    read(tree);
  } else {
    octomap::OcTree tree(h.res);
    read(tree);
  }
  if (c.occupied.empty()) throw InputError(file, "data", "the tree has no occupied voxel: nothing to draw");
  return c;
}

}  // namespace pilepick
