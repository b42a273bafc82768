// Dense grid <-> OctoMap trees. The tree is built top-down from a pyramid of the grid:
// every octree cell that is uniformly free or occupied becomes one leaf, so the result is
// already pruned and no node is created only to be deleted again (inserting voxel by voxel
// and pruning afterwards allocates every voxel first).
#include <array>
#include <charconv>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include "pilepick/core/label_palette.h"
#include "voxel_grid.h"

namespace pilepick::occupancy_detail {
namespace {

constexpr int kTreeDepth = 16;  // OctoMap's fixed depth: keys are 16 bits
constexpr std::uint32_t kAbsent = 0;
constexpr std::uint32_t kFree = 1;
constexpr std::uint32_t kOccupied = 2;  // + label in the colour tree
constexpr std::uint32_t kMixed = std::numeric_limits<std::uint32_t>::max();

// Gives the builder the root pointer, which OctoMap creates only inside its own updates.
template <class Base>
class Buildable : public Base {
public:
  explicit Buildable(double resolution) : Base(resolution) {}
  typename Base::NodeType* makeRoot() {
    this->root = new typename Base::NodeType();
    this->tree_size = 1;
    this->size_changed = true;
    return this->root;
  }
};

// One level of the pyramid: a code per octree cell of that size touching the grid.
struct Level {
  std::array<int, 3> lo{}, n{};
  std::vector<std::uint32_t> code;
  std::uint32_t at(int x, int y, int z) const {
    x -= lo[0], y -= lo[1], z -= lo[2];
    if (x < 0 || y < 0 || z < 0 || x >= n[0] || y >= n[1] || z >= n[2]) return kAbsent;
    return code[(static_cast<std::size_t>(z) * n[1] + y) * n[0] + x];
  }
};

// Level l holds cells of 2^l voxels per edge, in OctoMap key units shifted right by l.
std::vector<Level> pyramid(const VoxelGrid& g, std::vector<std::uint32_t> leaves) {
  std::vector<Level> levels(kTreeDepth + 1);
  levels[0].lo = g.lo;
  levels[0].n = g.n;
  levels[0].code = std::move(leaves);
  for (int l = 1; l <= kTreeDepth; ++l) {
    const Level& below = levels[l - 1];
    Level& level = levels[l];
    for (int a = 0; a < 3; ++a) {
      level.lo[a] = below.lo[a] >> 1;
      level.n[a] = ((below.lo[a] + below.n[a] - 1) >> 1) - level.lo[a] + 1;
    }
    level.code.resize(static_cast<std::size_t>(level.n[0]) * level.n[1] * level.n[2]);
    std::size_t k = 0;
    for (int z = 0; z < level.n[2]; ++z)
      for (int y = 0; y < level.n[1]; ++y)
        for (int x = 0; x < level.n[0]; ++x) {
          const int bx = 2 * (level.lo[0] + x), by = 2 * (level.lo[1] + y), bz = 2 * (level.lo[2] + z);
          const std::uint32_t first = below.at(bx, by, bz);
          bool uniform = first != kMixed;
          for (int i = 1; i < 8 && uniform; ++i)
            uniform = below.at(bx + (i & 1), by + ((i >> 1) & 1), bz + (i >> 2)) == first;
          level.code[k++] = uniform ? first : kMixed;  // eight absent children: absent
        }
  }
  return levels;
}

// Creates the children of `node` (a cell of `level`) present in the pyramid; child index
// bits are x, y, z as in OcTreeBaseImpl's computeChildIdx.
template <class Tree, class Leaf, class Inner>
void descend(Tree& tree, typename Tree::NodeType* node, const std::vector<Level>& levels, int level,
             const std::array<int, 3>& cell, const Leaf& leaf, const Inner& inner) {
  const Level& below = levels[level - 1];
  for (unsigned i = 0; i < 8; ++i) {
    const std::array<int, 3> c{2 * cell[0] + static_cast<int>(i & 1), 2 * cell[1] + static_cast<int>((i >> 1) & 1),
                               2 * cell[2] + static_cast<int>(i >> 2)};
    const std::uint32_t code = below.at(c[0], c[1], c[2]);
    if (code == kAbsent) continue;
    auto* child = tree.createNodeChild(node, i);
    if (code == kMixed)
      descend(tree, child, levels, level - 1, c, leaf, inner);
    else
      leaf(child, code);
  }
  inner(node);
}

template <class Tree, class Leaf, class Inner>
std::unique_ptr<Tree> build(const VoxelGrid& g, std::vector<std::uint32_t> leaves, const Leaf& leaf,
                            const Inner& inner) {
  auto tree = std::make_unique<Buildable<Tree>>(g.resolution);
  const std::vector<Level> levels = pyramid(g, std::move(leaves));
  const std::uint32_t top = levels[kTreeDepth].at(0, 0, 0);
  if (top == kMixed)
    descend(*tree, tree->makeRoot(), levels, kTreeDepth, {0, 0, 0}, leaf, inner);
  else if (top != kAbsent)
    leaf(tree->makeRoot(), top);  // the grid cannot span all of key space, but be exact
  return tree;
}

}  // namespace

std::unique_ptr<octomap::OcTree> toOcTree(const VoxelGrid& g) {
  std::vector<std::uint32_t> leaves(g.size());
  for (std::size_t i = 0; i < g.size(); ++i)
    leaves[i] = g.state[i] == VoxelState::Occupied ? kOccupied : g.state[i] == VoxelState::Free ? kFree : kAbsent;
  octomap::OcTree probe(g.resolution);  // clamping bounds: what readBinary assigns, so trees round-trip
  const float occupied = probe.getClampingThresMaxLog(), free = probe.getClampingThresMinLog();
  return build<octomap::OcTree>(
      g, std::move(leaves),
      [&](octomap::OcTreeNode* n, std::uint32_t code) { n->setLogOdds(code == kOccupied ? occupied : free); },
      [](octomap::OcTreeNode* n) { n->updateOccupancyChildren(); });
}

std::unique_ptr<octomap::OcTree> toObstacleTree(const VoxelGrid& g, std::uint16_t ignore_label,
                                                double unseen_free_above) {
  std::vector<std::uint32_t> leaves(g.size());
  for (int iz = 0; iz < g.n[2]; ++iz) {
    const bool high = g.centre(2, iz) > unseen_free_above;
    for (int iy = 0; iy < g.n[1]; ++iy)
      for (int ix = 0; ix < g.n[0]; ++ix) {
        const std::size_t i = g.index(ix, iy, iz);
        const bool unseen_high = high && g.state[i] == VoxelState::Unknown && g.label[i] == 0;
        const bool obstacle = g.state[i] != VoxelState::Free && !(ignore_label && g.label[i] == ignore_label) && !unseen_high;
        leaves[i] = obstacle ? kOccupied : kAbsent;
      }
  }
  octomap::OcTree probe(g.resolution);
  const float occupied = probe.getClampingThresMaxLog();
  return build<octomap::OcTree>(
      g, std::move(leaves), [&](octomap::OcTreeNode* n, std::uint32_t) { n->setLogOdds(occupied); },
      [](octomap::OcTreeNode* n) { n->updateOccupancyChildren(); });
}

std::unique_ptr<octomap::ColorOcTree> toColorOcTree(const VoxelGrid& g) {
  std::vector<std::uint32_t> leaves(g.size());
  for (std::size_t i = 0; i < g.size(); ++i)
    leaves[i] = g.state[i] == VoxelState::Occupied ? kOccupied + g.label[i]
                : g.state[i] == VoxelState::Free   ? kFree
                                                   : kAbsent;
  octomap::ColorOcTree probe(g.resolution);
  const float occupied = probe.getClampingThresMaxLog(), free = probe.getClampingThresMinLog();
  return build<octomap::ColorOcTree>(
      g, std::move(leaves),
      [&](octomap::ColorOcTreeNode* n, std::uint32_t code) {
        if (code == kFree) {
          n->setLogOdds(free);  // colour stays white, which ColorOcTree treats as unset
          return;
        }
        n->setLogOdds(occupied);
        const std::uint32_t label = code - kOccupied;
        const auto c = labelColour(static_cast<int>(label) - 1);
        n->setColor(c[0], c[1], c[2]);
      },
      [](octomap::ColorOcTreeNode* n) {
        n->updateOccupancyChildren();
        n->updateColorChildren();
      });
}

void fillFromOcTree(const octomap::OcTree& tree, VoxelGrid& g) {
  for (int iz = 0; iz < g.n[2]; ++iz)
    for (int iy = 0; iy < g.n[1]; ++iy)
      for (int ix = 0; ix < g.n[0]; ++ix) {
        const octomap::OcTreeKey key(static_cast<octomap::key_type>(g.lo[0] + ix),
                                     static_cast<octomap::key_type>(g.lo[1] + iy),
                                     static_cast<octomap::key_type>(g.lo[2] + iz));
        const octomap::OcTreeNode* node = tree.search(key);  // a pruned ancestor answers for its voxels
        const std::size_t i = g.index(ix, iy, iz);
        g.state[i] = !node                       ? VoxelState::Unknown
                     : tree.isNodeOccupied(node) ? VoxelState::Occupied
                                                 : VoxelState::Free;
        g.label[i] = 0;
      }
}

std::string binaryBytes(const octomap::OcTree& tree) {
  // The header of AbstractOccupancyOcTree::writeBinaryConst, written here because the
  // Debian library is built with its debug output on; the resolution in shortest
  // round-trip form instead of six digits.
  char res[32];
  const auto end = std::to_chars(res, res + sizeof res, tree.getResolution()).ptr;
  std::ostringstream out(std::ios::binary);
  out << "# Octomap OcTree binary file\n# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
      << "id " << tree.getTreeType() << "\nsize " << tree.size() << "\nres " << std::string(res, end) << "\ndata\n";
  tree.writeBinaryData(out);
  if (!out) throw std::runtime_error("occupancy: OctoMap could not serialise the tree");
  return out.str();
}

std::string fullBytes(const octomap::ColorOcTree& tree) {
  std::ostringstream out(std::ios::binary);
  tree.write(out);
  if (!out) throw std::runtime_error("occupancy: OctoMap could not serialise the colour tree");
  return out.str();
}

}  // namespace pilepick::occupancy_detail
