#include "pilepick/occupancy/octree_file.h"

#include <cstring>

#include "octree_format.h"
#include "pilepick/core/error.h"

namespace pilepick {
namespace {

using occupancy_detail::kTreeDepth;

// The leaves straight from the checked bytes (octree_format.cpp walks the same layout):
// building OctoMap's node tree only to iterate it would cost most of the time for large maps.
struct Walk {
  const std::string& bytes;
  bool binary;
  bool coloured;
  bool with_unknown;
  OctreeContents& out;
  std::size_t pos;
  std::vector<std::pair<Eigen::Vector3d, double>> absent;  // cells no node covers: centre, edge
  bool any_leaf = false, any_occupied = false;

  static Eigen::Vector3d childCentre(const Eigen::Vector3d& centre, double edge, unsigned i) {
    const double q = 0.25 * edge;
    return centre + Eigen::Vector3d((i & 1) ? q : -q, (i & 2) ? q : -q, (i & 4) ? q : -q);
  }

  static void extend(Bounds3& b, bool& any, const Eigen::Vector3d& centre, double edge) {
    const Eigen::Vector3d lo = centre.array() - 0.5 * edge, hi = centre.array() + 0.5 * edge;
    b.min = any ? b.min.cwiseMin(lo) : lo;
    b.max = any ? b.max.cwiseMax(hi) : hi;
    any = true;
  }

  void leaf(const Eigen::Vector3d& centre, double edge, int depth, bool occupied, const std::array<std::uint8_t, 3>& colour) {
    const std::size_t voxels = std::size_t{1} << (3 * (kTreeDepth - depth));
    ++out.leaves;
    extend(out.known, any_leaf, centre, edge);
    if (!occupied) {
      out.free_voxels += voxels;
      return;
    }
    out.occupied_voxels += voxels;
    extend(out.occupied_bounds, any_occupied, centre, edge);
    out.occupied.push_back({centre.cast<float>(), Eigen::Vector3f::Constant(static_cast<float>(edge)), colour});
  }

  // .bt: two bits per child, low bit first: 0 absent, 1 free leaf, 2 occupied leaf, 3 inner.
  void binaryNode(const Eigen::Vector3d& centre, double edge, int depth) {
    const unsigned bits = static_cast<unsigned char>(bytes[pos]) | static_cast<unsigned>(static_cast<unsigned char>(bytes[pos + 1])) << 8;
    pos += 2;
    for (unsigned i = 0; i < 8; ++i) {
      const unsigned code = (bits >> (2 * i)) & 3u;
      const Eigen::Vector3d c = childCentre(centre, edge, i);
      if (code == 0) {
        if (with_unknown) absent.push_back({c, 0.5 * edge});
      } else if (code == 3) {
        binaryNode(c, 0.5 * edge, depth + 1);
      } else {
        leaf(c, 0.5 * edge, depth + 1, code == 2, {255, 255, 255});
      }
    }
  }

  // .ot: each node's log-odds (and r g b), then a byte with a bit per existing child. A
  // node is occupied from log-odds 0 (probability 0.5), OctoMap's default threshold.
  void fullNode(const Eigen::Vector3d& centre, double edge, int depth) {
    float value = 0;
    std::memcpy(&value, bytes.data() + pos, sizeof value);
    pos += sizeof value;
    std::array<std::uint8_t, 3> colour{255, 255, 255};
    if (coloured) {
      for (int k = 0; k < 3; ++k) colour[k] = static_cast<std::uint8_t>(bytes[pos + k]);
      pos += 3;
    }
    const unsigned children = static_cast<unsigned char>(bytes[pos++]);
    if (children == 0) {
      leaf(centre, edge, depth, value >= 0.f, colour);
      return;
    }
    for (unsigned i = 0; i < 8; ++i) {
      const Eigen::Vector3d c = childCentre(centre, edge, i);
      if (children & (1u << i))
        fullNode(c, 0.5 * edge, depth + 1);
      else if (with_unknown)
        absent.push_back({c, 0.5 * edge});
    }
  }
};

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
  c.occupied.reserve(c.nodes / 2);  // most nodes of a mapped surface are occupied leaves
  Walk walk{bytes, h.binary, c.coloured, with_unknown, c, h.data, {}};
  const double root_edge = h.res * (1 << kTreeDepth);
  if (h.binary)
    walk.binaryNode(Eigen::Vector3d::Zero(), root_edge, 0);
  else
    walk.fullNode(Eigen::Vector3d::Zero(), root_edge, 0);
  // Leaf faces lie on the voxel grid; rounding keeps them there, so no sliver of a cell
  // is clipped off below.
  for (Bounds3* b : {&c.known, &c.occupied_bounds}) {
    b->min = (b->min / h.res).array().round() * h.res;
    b->max = (b->max / h.res).array().round() * h.res;
  }
  for (const auto& [centre, edge] : walk.absent) {
    const Eigen::Vector3d lo = (centre.array() - 0.5 * edge).matrix().cwiseMax(c.known.min);
    const Eigen::Vector3d hi = (centre.array() + 0.5 * edge).matrix().cwiseMin(c.known.max);
    if (((hi - lo).array() < 0.5 * h.res).any()) continue;  // outside what the tree knows
    c.unknown.push_back({(0.5 * (lo + hi)).cast<float>(), (hi - lo).cast<float>(), {255, 255, 255}});
  }
  if (c.occupied.empty()) throw InputError(file, "data", "the tree has no occupied voxel: nothing to draw");
  return c;
}

}  // namespace pilepick
