#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "pilepick/core/error.h"
#include "pilepick/occupancy/occupancy_map.h"
#include "temp_dir.h"

using namespace pilepick;

namespace {

// A 0.11 x 0.09 x 0.065 m box (segment 0) standing on the floor z = 0, seen from `eye` by
// a 160 x 120 camera (the reference intrinsics at a quarter of the size). Depth is the
// analytic Z-depth of each pixel's ray: box (slab test) or floor.
struct View {
  CameraModel camera;
  Image<float> depth;
  Image<std::uint16_t> labels;
};

const Eigen::Vector3d kBoxMin(-0.055, -0.045, 0.0), kBoxMax(0.055, 0.045, 0.065);

View boxOnFloor(const Eigen::Vector3d& eye = {0, 0, 0.6}) {
  View s;
  s.camera.width = 160;
  s.camera.height = 120;
  s.camera.fx = s.camera.fy = 615.0 / 4;
  s.camera.cx = 80;
  s.camera.cy = 60;
  s.camera.pose = lookAt(eye, Eigen::Vector3d::Zero());
  s.depth = Image<float>(160, 120);
  s.labels = Image<std::uint16_t>(160, 120);
  for (int v = 0; v < 120; ++v)
    for (int u = 0; u < 160; ++u) {
      // Camera z of the direction is 1, so the ray parameter is the Z-depth.
      const Eigen::Vector3d dir = s.camera.pose.linear() *
                                  Eigen::Vector3d((u - s.camera.cx) / s.camera.fx, (v - s.camera.cy) / s.camera.fy, 1);
      double enter = 0, leave = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a) {
        double t0 = (kBoxMin[a] - eye[a]) / dir[a], t1 = (kBoxMax[a] - eye[a]) / dir[a];
        if (t0 > t1) std::swap(t0, t1);
        enter = std::max(enter, t0);
        leave = std::min(leave, t1);
      }
      const bool box = enter <= leave;
      s.depth.at(u, v) = static_cast<float>(box ? enter : -eye.z() / dir.z());
      s.labels.at(u, v) = box ? 1 : 0;
    }
  return s;
}

Bounds3 binBounds() { return {{-0.2, -0.15, 0.0}, {0.2, 0.15, 0.25}}; }

OccupancyConfig cm() {
  OccupancyConfig c;
  c.resolution = 0.01;
  return c;
}

OccupancyMap projective(const View& s = boxOnFloor()) {
  return OccupancyMap::fromDepth(s.depth, s.camera, s.labels, binBounds(), cm());
}

// Every voxel centre of binBounds() at 1 cm.
template <class F>
void forEachCentre(const F& f) {
  for (int iz = 0; iz < 25; ++iz)
    for (int iy = 0; iy < 30; ++iy)
      for (int ix = 0; ix < 40; ++ix) f(Eigen::Vector3d(-0.195 + 0.01 * ix, -0.145 + 0.01 * iy, 0.005 + 0.01 * iz));
}

OrientedBox boxAt(const Eigen::Vector3d& center, const Eigen::Vector3d& size) {
  OrientedBox b;
  b.center = center;
  b.size = size;
  return b;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(OccupancyMap, CoversTheVoxelCentresInsideTheBounds) {
  const OccupancyMap m = projective();
  EXPECT_EQ(m.voxels(), 40u * 30u * 25u);
  EXPECT_DOUBLE_EQ(m.resolution(), 0.01);
  const OccupancyMap::Counts c = m.counts();
  EXPECT_EQ(c.occupied + c.free + c.unknown, m.voxels());
  EXPECT_EQ(m.state({0, 0, 0.3}), VoxelState::Unknown);  // above the bounds
  EXPECT_EQ(m.label({0, 0, 0.3}), -1);
}

TEST(OccupancyMap, SurfaceVoxelIsOccupiedAndCarriesItsSegment) {
  const OccupancyMap m = projective();
  EXPECT_EQ(m.state({0.005, 0.005, 0.065}), VoxelState::Occupied);  // the top face, z = 0.065
  EXPECT_EQ(m.label({0.005, 0.005, 0.065}), 0);
  EXPECT_EQ(m.state({-0.045, 0.035, 0.061}), VoxelState::Occupied);
  EXPECT_EQ(m.label({-0.045, 0.035, 0.061}), 0);
}

TEST(OccupancyMap, SpaceBetweenCameraAndSurfaceIsFree) {
  const OccupancyMap m = projective();
  EXPECT_EQ(m.state({0.005, 0.005, 0.2}), VoxelState::Free);   // above the box
  EXPECT_EQ(m.state({0.005, 0.005, 0.075}), VoxelState::Free);  // just above its top
  EXPECT_EQ(m.state({0.15, 0.1, 0.1}), VoxelState::Free);       // above the floor
  EXPECT_EQ(m.label({0.15, 0.1, 0.1}), -1);
}

TEST(OccupancyMap, SpaceBehindTheTopIsUnknownAndHiddenByTheBox) {
  const OccupancyMap m = projective();
  EXPECT_EQ(m.state({0.005, 0.005, 0.03}), VoxelState::Unknown);
  EXPECT_EQ(m.label({0.005, 0.005, 0.03}), 0);
  EXPECT_EQ(m.state({0.005, 0.005, 0.005}), VoxelState::Unknown);
}

TEST(OccupancyMap, OccupantsNameTheSegmentInTheWayUnlessItIsIgnored) {
  const OccupancyMap m = projective();
  const OrientedBox around = boxAt({0, 0, 0.035}, {0.12, 0.10, 0.07});
  EXPECT_EQ(m.occupants(around), std::vector<int>{0});
  EXPECT_EQ(m.occupants(around, 3), std::vector<int>{0});
  EXPECT_TRUE(m.occupants(around, 0).empty());
  EXPECT_TRUE(m.occupants(boxAt({0.12, 0.08, 0.17}, {0.04, 0.04, 0.04})).empty());  // free air
}

TEST(OccupancyMap, BlockedByTheObjectUnlessItIsIgnored) {
  const OccupancyMap m = projective();
  const OrientedBox around = boxAt({0, 0, 0.035}, {0.12, 0.10, 0.07});
  EXPECT_TRUE(m.blocked(around));
  EXPECT_TRUE(m.blocked(around, 3));   // another segment's label does not clear it
  EXPECT_FALSE(m.blocked(around, 0));  // its own top and its unseen inside do
  EXPECT_FALSE(m.blocked(boxAt({0.12, 0.08, 0.17}, {0.04, 0.04, 0.04})));  // free air
  EXPECT_FALSE(m.blocked(boxAt({0, 0, 0.5}, {0.1, 0.1, 0.1})));             // outside the bounds
  // A rotated box reaching from the air down into the object is blocked.
  OrientedBox finger = boxAt({0.04, 0.0, 0.08}, {0.02, 0.01, 0.05});
  finger.rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY());
  EXPECT_TRUE(m.blocked(finger));
}

TEST(OccupancyMap, AgreesWithOctoMapRayInsertion) {
  for (const Eigen::Vector3d& eye : {Eigen::Vector3d(0, 0, 0.6), Eigen::Vector3d(0.05, -0.12, 0.58)}) {
    const View s = boxOnFloor(eye);
    const OccupancyMap fast = OccupancyMap::fromDepth(s.depth, s.camera, s.labels, binBounds(), cm());
    const OccupancyMap reference = OccupancyMap::fromRayInsertion(s.depth, s.camera, binBounds(), cm());
    EXPECT_GE(OccupancyMap::agreement(fast, reference), 0.98) << "eye " << eye.transpose();
    EXPECT_EQ(fast.counts().occupied, reference.counts().occupied);  // same end-point rule
    // Voxels half hidden by the box's edges are free in both, as some ray crosses them:
    // judged by the centre's pixel alone, over 1 % of the voxels here would stay unknown.
    const double free_fast = static_cast<double>(fast.counts().free);
    EXPECT_NEAR(free_fast, static_cast<double>(reference.counts().free), 1e-3 * fast.voxels());
  }
}

TEST(OccupancyMap, ResultDoesNotDependOnTheThreadCount) {
  const View s = boxOnFloor({0.05, -0.12, 0.58});
  OccupancyConfig one = cm(), two = cm();
  one.threads = 1;
  two.threads = 2;
  const OccupancyMap a = OccupancyMap::fromDepth(s.depth, s.camera, s.labels, binBounds(), one);
  const OccupancyMap b = OccupancyMap::fromDepth(s.depth, s.camera, s.labels, binBounds(), two);
  EXPECT_EQ(OccupancyMap::agreement(a, b), 1.0);
  forEachCentre([&](const Eigen::Vector3d& p) { ASSERT_EQ(a.label(p), b.label(p)) << p.transpose(); });
}

TEST(OccupancyMap, BtRoundTripKeepsEveryState) {
  const pilepick::testing::TempDir dir;
  const OccupancyMap m = projective(boxOnFloor({0.05, -0.12, 0.58}));
  const auto path = dir.path() / "maps" / "pile.bt";
  m.writeBt(path);
  const OccupancyMap back = OccupancyMap::readBt(path, binBounds());
  EXPECT_EQ(OccupancyMap::agreement(m, back), 1.0);
  forEachCentre([&](const Eigen::Vector3d& p) { ASSERT_EQ(m.state(p), back.state(p)) << p.transpose(); });
  EXPECT_EQ(back.counts().unknown, m.counts().unknown);  // unknown stays unknown, not free
  EXPECT_EQ(back.label({0.005, 0.005, 0.065}), -1);       // .bt holds no labels
  EXPECT_EQ(back.octreeSize(), m.octreeSize());
  // Written through a temporary sibling: only the file itself is left.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(path.parent_path()), {}), 1);
}

TEST(OccupancyMap, OtIsAColorOcTreeFile) {
  const pilepick::testing::TempDir dir;
  const auto path = dir.path() / "pile.ot";
  projective().writeOt(path);
  const std::string bytes = readAll(path.string());
  EXPECT_EQ(bytes.rfind("# Octomap OcTree file", 0), 0u);
  EXPECT_NE(bytes.find("\nid ColorOcTree\n"), std::string::npos);
  EXPECT_NE(bytes.find("\nres 0.01\n"), std::string::npos);
}

TEST(OccupancyMap, ReadBtRejectsMissingEmptyTruncatedAndCorruptFiles) {
  const pilepick::testing::TempDir dir;
  const auto good = dir.path() / "good.bt";
  projective().writeBt(good);
  const std::string bytes = readAll(good.string());
  const std::size_t data = bytes.find("\ndata\n") + 6;
  ASSERT_LT(data, bytes.size());

  EXPECT_THROW(OccupancyMap::readBt(dir.path() / "missing.bt", binBounds()), InputError);
  EXPECT_THROW(OccupancyMap::readBt(dir.write("empty.bt", ""), binBounds()), InputError);
  EXPECT_THROW(OccupancyMap::readBt(dir.write("text.bt", "hello\n"), binBounds()), InputError);
  EXPECT_THROW(OccupancyMap::readBt(dir.write("header.bt", bytes.substr(0, data - 8)), binBounds()), InputError);
  EXPECT_THROW(OccupancyMap::readBt(dir.write("half.bt", bytes.substr(0, data + (bytes.size() - data) / 2)),
                                    binBounds()),
               InputError);
  EXPECT_THROW(OccupancyMap::readBt(dir.write("short.bt", bytes.substr(0, bytes.size() - 1)), binBounds()),
               InputError);
  EXPECT_THROW(OccupancyMap::readBt(dir.write("long.bt", bytes + "xx"), binBounds()), InputError);
  // Every child "has children", all the way down: OctoMap's own reader would recurse forever.
  EXPECT_THROW(OccupancyMap::readBt(dir.write("ff.bt", bytes.substr(0, data) + std::string(4096, '\xff')),
                                    binBounds()),
               InputError);
  std::string bad_res = bytes;
  bad_res.replace(bad_res.find("res 0.01"), 8, "res -0.1");
  EXPECT_THROW(OccupancyMap::readBt(dir.write("res.bt", bad_res), binBounds()), InputError);
  try {
    OccupancyMap::readBt(dir.write("cut.bt", bytes.substr(0, data + 3)), binBounds());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.bt: data: "), std::string::npos) << e.what();
  }
}

TEST(OccupancyMap, ReadBtOfFlippedBytesReadsOrThrowsInputError) {
  const pilepick::testing::TempDir dir;
  const auto good = dir.path() / "good.bt";
  projective().writeBt(good);
  const std::string bytes = readAll(good.string());
  std::mt19937 rng(7);
  int read = 0, rejected = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::string bad = bytes;
    for (int k = 0; k < 3; ++k) bad[rng() % bad.size()] ^= static_cast<char>(1 + rng() % 255);
    try {
      OccupancyMap::readBt(dir.write("flipped.bt", bad), binBounds());
      ++read;  // e.g. a free child turned occupied: still a well-formed tree
    } catch (const InputError&) {
      ++rejected;
    }
  }
  EXPECT_EQ(read + rejected, 60);
  EXPECT_GT(rejected, 0);
}

TEST(OccupancyMap, AllNaNDepthLeavesEverythingUnknown) {
  View s = boxOnFloor();
  std::fill(s.depth.data.begin(), s.depth.data.end(), std::numeric_limits<float>::quiet_NaN());
  const OccupancyMap m = OccupancyMap::fromDepth(s.depth, s.camera, s.labels, binBounds(), cm());
  EXPECT_EQ(m.counts().unknown, m.voxels());
  EXPECT_EQ(m.label({0.005, 0.005, 0.03}), -1);  // nothing hides it: it was not seen at all
  EXPECT_TRUE(m.blocked(boxAt({0.12, 0.08, 0.17}, {0.04, 0.04, 0.04}), 0));
  const OccupancyMap ref = OccupancyMap::fromRayInsertion(s.depth, s.camera, binBounds(), cm());
  EXPECT_EQ(OccupancyMap::agreement(m, ref), 1.0);
  const pilepick::testing::TempDir dir;
  m.writeBt(dir.path() / "empty.bt");  // no nodes at all
  EXPECT_EQ(OccupancyMap::readBt(dir.path() / "empty.bt", binBounds()).counts().unknown, m.voxels());
}

TEST(OccupancyMap, LabelsAreOptional) {
  const View s = boxOnFloor();
  const OccupancyMap m = OccupancyMap::fromDepth(s.depth, s.camera, {}, binBounds(), cm());
  EXPECT_EQ(m.state({0.005, 0.005, 0.065}), VoxelState::Occupied);
  EXPECT_EQ(m.label({0.005, 0.005, 0.065}), -1);
  EXPECT_EQ(OccupancyMap::agreement(m, projective()), 1.0);
}

TEST(OccupancyMap, MismatchedImagesAndBadBoundsAreInvalidArguments) {
  const View s = boxOnFloor();
  EXPECT_THROW(OccupancyMap::fromDepth(s.depth, s.camera, Image<std::uint16_t>(80, 60), binBounds(), cm()),
               std::invalid_argument);
  EXPECT_THROW(OccupancyMap::fromDepth(Image<float>(80, 60), s.camera, s.labels, binBounds(), cm()),
               std::invalid_argument);
  EXPECT_THROW(OccupancyMap::fromRayInsertion(Image<float>(160, 120, 3), s.camera, binBounds(), cm()),
               std::invalid_argument);
  EXPECT_THROW(OccupancyMap::fromDepth(s.depth, s.camera, s.labels, {{0, 0, 0}, {-1, 1, 1}}, cm()),
               std::invalid_argument);
  OccupancyConfig zero;
  zero.resolution = 0;
  EXPECT_THROW(OccupancyMap::fromDepth(s.depth, s.camera, s.labels, binBounds(), zero), std::invalid_argument);
  OccupancyConfig fine;
  fine.resolution = 1e-5;  // 10^12 voxels
  EXPECT_THROW(OccupancyMap::fromDepth(s.depth, s.camera, s.labels, binBounds(), fine), std::invalid_argument);
  const OccupancyMap a = projective();
  const OccupancyMap b = OccupancyMap::fromDepth(s.depth, s.camera, s.labels, binBounds(), {});
  EXPECT_THROW(OccupancyMap::agreement(a, b), std::invalid_argument);
}

TEST(OccupancyMap, CopiesAreIndependentAndEqual) {
  const OccupancyMap m = projective();
  OccupancyMap copy = m;
  EXPECT_EQ(OccupancyMap::agreement(m, copy), 1.0);
  EXPECT_EQ(copy.octreeSize(), m.octreeSize());
  OccupancyMap moved = std::move(copy);
  EXPECT_EQ(moved.counts().occupied, m.counts().occupied);
}
