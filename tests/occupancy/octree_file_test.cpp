// Any OctoMap file opens for drawing: trees OctoMap itself wrote (binary and full, plain
// and coloured), pruned leaves kept whole, the unknown space between, and bad files refused.
#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <octomap/ColorOcTree.h>
#include <octomap/CountingOcTree.h>
#include <octomap/OcTree.h>

#include "pilepick/core/error.h"
#include "pilepick/occupancy/octree_file.h"
#include "temp_dir.h"

using namespace pilepick;

namespace {

// A recorded-cloud-like scan: a 10 x 10 cm patch of floor seen from 0.5 m above,
// inserted as OctoMap's own users do.
octomap::OcTree scannedFloor(double res) {
  octomap::OcTree tree(res);
  octomap::Pointcloud cloud;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) cloud.push_back(-0.0495f + 0.0025f * i, -0.0495f + 0.0025f * j, 0.001f);
  tree.insertPointCloud(cloud, octomap::point3d(0, 0, 0.5));
  return tree;
}

std::size_t occupiedLeaves(const octomap::OcTree& tree) {
  std::size_t n = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) n += tree.isNodeOccupied(*it);
  return n;
}

TEST(OctreeFile, ATreeOctoMapWroteOpensInBothFormats) {
  const pilepick::testing::TempDir dir;
  octomap::OcTree tree = scannedFloor(0.01);
  ASSERT_TRUE(tree.writeBinary((dir.path() / "scan.bt").string()));
  ASSERT_TRUE(tree.write((dir.path() / "scan.ot").string()));
  for (const char* name : {"scan.bt", "scan.ot"}) {
    const OctreeContents c = readOctreeFile(dir.path() / name);
    EXPECT_EQ(c.type, "OcTree") << name;
    EXPECT_FALSE(c.coloured);
    EXPECT_DOUBLE_EQ(c.resolution, 0.01);
    EXPECT_EQ(c.nodes, tree.size());
    EXPECT_EQ(c.occupied.size(), occupiedLeaves(tree)) << name;
    // The floor patch at z = 0.001 lies in the voxel layer [0, 0.01).
    EXPECT_NEAR(c.occupied_bounds.min.z(), 0.0, 1e-6);
    EXPECT_NEAR(c.occupied_bounds.max.z(), 0.01, 1e-6);
    EXPECT_NEAR(c.occupied_bounds.min.x(), -0.05, 1e-6);
    EXPECT_NEAR(c.occupied_bounds.max.x(), 0.05, 1e-6);
    EXPECT_GT(c.free_voxels, 0u);
  }
}

TEST(OctreeFile, PrunedLeavesStayOneBlock) {
  const pilepick::testing::TempDir dir;
  octomap::OcTree tree(0.01);
  // An aligned 8 x 8 x 8 block of occupied voxels prunes to one node three levels up.
  for (int x = 0; x < 8; ++x)
    for (int y = 0; y < 8; ++y)
      for (int z = 0; z < 8; ++z) tree.updateNode(octomap::point3d(0.005f + 0.01f * x, 0.005f + 0.01f * y, 0.005f + 0.01f * z), true);
  tree.updateInnerOccupancy();
  tree.prune();
  ASSERT_TRUE(tree.writeBinary((dir.path() / "block.bt").string()));
  const OctreeContents c = readOctreeFile(dir.path() / "block.bt");
  ASSERT_EQ(c.occupied.size(), 1u);
  EXPECT_TRUE(c.occupied[0].size.isApprox(Eigen::Vector3f::Constant(0.08f)));
  EXPECT_TRUE(c.occupied[0].centre.isApprox(Eigen::Vector3f::Constant(0.04f)));
  EXPECT_EQ(c.occupied_voxels, 512u);
}

TEST(OctreeFile, UnknownSpaceFillsWhatTheLeavesLeaveOfTheirBox) {
  const pilepick::testing::TempDir dir;
  octomap::OcTree tree(0.01);
  tree.updateNode(octomap::point3d(0.005f, 0.005f, 0.005f), true);
  tree.updateNode(octomap::point3d(0.095f, 0.065f, 0.035f), false);
  ASSERT_TRUE(tree.writeBinary((dir.path() / "two.bt").string()));
  const OctreeContents c = readOctreeFile(dir.path() / "two.bt", true);
  ASSERT_EQ(c.occupied.size(), 1u);
  EXPECT_EQ(c.leaves, 2u);
  // The box of the two leaves is 10 x 7 x 4 voxels: all but two of them unknown.
  double volume = 0;
  for (const OctreeBlock& b : c.unknown) {
    volume += b.size.prod();
    EXPECT_TRUE((b.centre.cast<double>().array() > c.known.min.array()).all());
    EXPECT_TRUE((b.centre.cast<double>().array() < c.known.max.array()).all());
  }
  EXPECT_NEAR(volume, (10 * 7 * 4 - 2) * 1e-6, 1e-9);
  EXPECT_TRUE(readOctreeFile(dir.path() / "two.bt").unknown.empty());  // only when asked
}

TEST(OctreeFile, AColourTreeKeepsItsColours) {
  const pilepick::testing::TempDir dir;
  octomap::ColorOcTree tree(0.01);
  tree.updateNode(octomap::point3d(0.005f, 0.005f, 0.005f), true)->setColor(230, 25, 75);
  tree.updateNode(octomap::point3d(0.035f, 0.005f, 0.005f), true)->setColor(0, 130, 200);
  ASSERT_TRUE(tree.write((dir.path() / "colour.ot").string()));
  const OctreeContents c = readOctreeFile(dir.path() / "colour.ot");
  EXPECT_TRUE(c.coloured);
  ASSERT_EQ(c.occupied.size(), 2u);
  const auto colourAt = [&](float x) {
    for (const OctreeBlock& b : c.occupied)
      if (std::abs(b.centre.x() - x) < 1e-4) return b.colour;
    return std::array<std::uint8_t, 3>{};
  };
  EXPECT_EQ(colourAt(0.005f), (std::array<std::uint8_t, 3>{230, 25, 75}));
  EXPECT_EQ(colourAt(0.035f), (std::array<std::uint8_t, 3>{0, 130, 200}));
}

// Every leaf where OctoMap's own iterator puts it, for a tree with pruned nodes at many
// levels, in both formats.
TEST(OctreeFile, LeavesAreWhereOctoMapPutsThem) {
  const pilepick::testing::TempDir dir;
  octomap::OcTree tree(0.01);
  std::uint32_t state = 12345;
  const auto next = [&] { return state = state * 1664525u + 1013904223u; };
  for (int i = 0; i < 3000; ++i) {
    const float x = static_cast<int>(next() % 40) * 0.01f - 0.2f + 0.005f, y = static_cast<int>(next() % 40) * 0.01f - 0.2f + 0.005f,
                z = static_cast<int>(next() % 8) * 0.01f + 0.005f;
    tree.updateNode(octomap::point3d(x, y, z), next() % 3 != 0);
  }
  for (int x = 0; x < 16; ++x)  // and a solid block that prunes
    for (int y = 0; y < 16; ++y)
      for (int z = 0; z < 16; ++z) tree.updateNode(octomap::point3d(0.3f + 0.01f * x + 0.005f, 0.01f * y + 0.005f, 0.01f * z + 0.005f), true);
  tree.prune();
  std::vector<std::array<float, 4>> expected;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it)
    if (tree.isNodeOccupied(*it)) expected.push_back({it.getX(), it.getY(), it.getZ(), static_cast<float>(it.getSize())});
  std::sort(expected.begin(), expected.end());
  ASSERT_TRUE(tree.writeBinary((dir.path() / "random.bt").string()));
  ASSERT_TRUE(tree.write((dir.path() / "random.ot").string()));
  for (const char* name : {"random.bt", "random.ot"}) {
    const OctreeContents c = readOctreeFile(dir.path() / name);
    std::vector<std::array<float, 4>> got;
    for (const OctreeBlock& b : c.occupied) got.push_back({b.centre.x(), b.centre.y(), b.centre.z(), b.size.x()});
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got.size(), expected.size()) << name;
    for (std::size_t i = 0; i < got.size(); ++i)
      for (int k = 0; k < 4; ++k) ASSERT_NEAR(got[i][k], expected[i][k], 1e-6) << name << " leaf " << i;
  }
}

void expectRefused(const std::filesystem::path& file, const std::string& field, const std::string& words) {
  try {
    readOctreeFile(file);
    ADD_FAILURE() << file << " was read";
  } catch (const InputError& e) {
    if (!field.empty()) EXPECT_NE(std::string(e.what()).find(": " + field + ": "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

void write(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

TEST(OctreeFile, BadFilesAreRefusedWithTheirReason) {
  const pilepick::testing::TempDir dir;
  write(dir.path() / "empty.bt", "");
  expectRefused(dir.path() / "empty.bt", "", "empty file");
  write(dir.path() / "text.bt", "hello\n");
  expectRefused(dir.path() / "text.bt", "", "not an OctoMap file");

  octomap::OcTree tree = scannedFloor(0.01);
  std::ostringstream bt;
  tree.writeBinary(bt);
  const std::string bytes = bt.str();
  write(dir.path() / "cut.bt", bytes.substr(0, bytes.size() - 40));
  expectRefused(dir.path() / "cut.bt", "data", "truncated");
  std::ostringstream ot;
  tree.write(ot);
  write(dir.path() / "cut.ot", ot.str().substr(0, ot.str().size() - 9));
  expectRefused(dir.path() / "cut.ot", "data", "truncated");

  octomap::OcTree nothing(0.01);
  ASSERT_TRUE(nothing.writeBinary((dir.path() / "nothing.bt").string()));
  expectRefused(dir.path() / "nothing.bt", "size", "empty");

  octomap::OcTree only_free(0.01);
  only_free.updateNode(octomap::point3d(0, 0, 0), false);
  ASSERT_TRUE(only_free.writeBinary((dir.path() / "free.bt").string()));
  expectRefused(dir.path() / "free.bt", "data", "no occupied voxel");

  octomap::CountingOcTree counts(0.01);
  counts.updateNode(octomap::point3d(0, 0, 0));
  ASSERT_TRUE(counts.write((dir.path() / "counts.ot").string()));
  expectRefused(dir.path() / "counts.ot", "id", "is not a tree pilepick can read");
}

}  // namespace
