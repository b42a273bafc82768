#include "pilepick/fusion/mask_reach.h"

#include <cmath>

#include <gtest/gtest.h>

#include "frames.h"
#include "pilepick/fusion/fusion.h"

using namespace pilepick;
using namespace pilepick::testing;

namespace {

Mask square(int size, int x0, int y0, int x1, int y1) {
  Mask m(size, size, 1, 0);
  for (int v = y0; v < y1; ++v)
    for (int u = x0; u < x1; ++u) m.at(u, v) = 1;
  return m;
}

Instance learned(const Mask& full) {
  Instance i;
  i.full = full;
  i.box = boundingBox(full);
  return i;
}

std::size_t ownedOf(const Image<std::uint16_t>& owners, const Frame& f, std::uint16_t label, int object) {
  std::size_t n = 0;
  for (std::size_t p = 0; p < owners.pixels(); ++p) n += owners.data[p] == label && f.visible.data[p] == object + 1;
  return n;
}

}  // namespace

TEST(MaskReach, TheRingIsUnsureAndStaysWhereItMayClaim) {
  Instances in{learned(square(20, 5, 5, 8, 8))};
  in[0].score = 0.7f;
  const Instances out = reachingMasks(in, 2);
  EXPECT_EQ(out[0].full.data, square(20, 3, 3, 10, 10).data);
  EXPECT_EQ(out[0].box, (PixelBox{3, 3, 7, 7}));
  EXPECT_EQ(out[0].sure.data, in[0].full.data);  // all of the mask was sure, none of the ring
  EXPECT_FLOAT_EQ(out[0].score, 0.7f);

  // A mask that says what it is sure of keeps it; no pixel it may not claim stays in it.
  in[0].sure = square(20, 6, 6, 8, 8);
  const Mask left_part = square(20, 0, 0, 7, 20);
  const Instances limited = reachingMasks(in, 2, left_part);
  EXPECT_EQ(limited[0].full.data, square(20, 3, 3, 7, 10).data);
  EXPECT_EQ(limited[0].sure.data, square(20, 6, 6, 7, 8).data);
  EXPECT_EQ(reachingMasks(in, 0, left_part)[0].full.data, square(20, 5, 5, 7, 8).data);

  // A mask at the image's edge grows inside the image only.
  const Instances corner = reachingMasks({learned(square(20, 0, 0, 2, 2))}, 3);
  EXPECT_EQ(corner[0].full.data, square(20, 0, 0, 5, 5).data);
}

TEST(MaskReach, GivenVisibleMasksAndNoReachLeaveTheMasksAlone) {
  Instance given = learned(square(20, 5, 5, 8, 8));
  given.visible = square(20, 5, 5, 8, 7);
  const Instances out = reachingMasks({given, learned(square(20, 10, 10, 12, 12))}, 0);
  EXPECT_EQ(out[0].full.data, given.full.data);
  EXPECT_EQ(out[1].full.data, square(20, 10, 10, 12, 12).data);
  EXPECT_EQ(reachingMasks({given}, 4, Mask(20, 20, 1, 0))[0].full.data, given.full.data);
  EXPECT_THROW(reachingMasks({given}, -1), std::invalid_argument);
  EXPECT_THROW(reachingMasks({learned(square(20, 5, 5, 8, 8))}, 2, Mask(10, 10, 1, 1)), std::invalid_argument);
}

TEST(MaskReach, EachMaskTakesInWhatItsObjectOwns) {
  Instance a = learned(square(20, 5, 5, 8, 8));
  a.sure = square(20, 6, 6, 7, 7);
  const Instance b = learned(square(20, 10, 10, 12, 12));
  Image<std::uint16_t> owners(20, 20, 1, 0);
  owners.at(9, 5) = 1;   // a's, beyond its mask
  owners.at(12, 12) = 2; // b's, beyond its mask
  owners.at(6, 6) = 2;   // b's, inside a's mask: b takes it in, a keeps it
  const Instances out = withOwnedSurfaces({a, b}, owners);
  Mask a_full = a.full, a_sure = a.sure, b_full = b.full;
  a_full.at(9, 5) = a_sure.at(9, 5) = 1;
  b_full.at(12, 12) = b_full.at(6, 6) = 1;
  EXPECT_EQ(out[0].full.data, a_full.data);
  EXPECT_EQ(out[0].sure.data, a_sure.data);
  EXPECT_EQ(out[0].box, (PixelBox{5, 5, 5, 3}));
  EXPECT_EQ(out[1].full.data, b_full.data);
  EXPECT_TRUE(out[1].sure.empty());  // b is sure of all of it, as before
  EXPECT_THROW(withOwnedSurfaces({a}, Image<std::uint16_t>(10, 10, 1, 0)), std::invalid_argument);
  EXPECT_TRUE(withOwnedSurfaces({Instance{}}, owners)[0].full.empty());
}

TEST(MaskReach, ClaimableSurfaceLiesAboveTheSupportAndInsideTheRegion) {
  Image<float> cloud(4, 1, 3, 0.f);
  auto set = [&](int u, float x, float y, float z) {
    cloud.at(u, 0, 0) = x;
    cloud.at(u, 0, 1) = y;
    cloud.at(u, 0, 2) = z;
  };
  set(0, 0.f, 0.f, 0.002f);  // on the floor, within the clearance
  set(1, 0.f, 0.f, 0.010f);  // on an object
  set(2, 0.5f, 0.f, 0.010f); // beyond the wall
  set(3, 0.f, 0.f, NAN);     // no return
  CameraModel camera;        // the camera frame is the world frame
  camera.pose = Eigen::Isometry3d::Identity();
  OrientedBox bin;
  bin.size = {0.4, 0.3, 1.0};
  const Mask m = claimableSurface(cloud, camera, 0.0, bin, 0.003);
  EXPECT_EQ(m.data, (std::vector<std::uint8_t>{0, 1, 0, 0}));
  EXPECT_EQ(claimableSurface(cloud, camera, std::nullopt, std::nullopt, 0.003).data,
            (std::vector<std::uint8_t>{1, 1, 1, 0}));
  EXPECT_THROW(claimableSurface(Image<float>(4, 1, 1, 0.f), camera, 0.0, bin, 0.003), std::invalid_argument);
}

// A small box lies on a large one. The small box's learned mask stops 5 px short of its
// seen top; the large box's full mask reaches under it, sure. Without a reach the large box
// takes the small one's rim, and its own top seems to rise to the small box's.
TEST(MaskReach, AMaskThatStopsShortOfItsSeenTopStillOwnsIt) {
  const Frame f = overheadFrame({boxBody(0.20, 0.15, 0.05, {0, 0, 0.025}, 1),
                                 boxBody(0.10, 0.08, 0.04, {0.02, 0.01, 0.07}, 2)});
  Instances inst = fullMasksOnly(f);
  ASSERT_EQ(inst.size(), 2u);
  inst[1].full = shaved(inst[1].full, 5);
  inst[1].box = boundingBox(inst[1].full);
  const std::size_t seen_small = countPixels(f.visibleMask(1));
  ASSERT_GT(seen_small, 2000u);

  FusionConfig cfg;
  const Fusion before = fuse(f.cloud, f.camera, inst, {}, cfg);
  EXPECT_LT(ownedOf(before.owners, f, 2, 1), seen_small * 90 / 100);
  EXPECT_GT(ownedOf(before.owners, f, 1, 1), seen_small * 5 / 100);  // the large box holds the rim
  EXPECT_GT(before.segments[0].top.z(), 0.08);

  cfg.mask_reach_px = 8;
  const Fusion after = fuse(f.cloud, f.camera, inst, {}, cfg);
  EXPECT_GT(ownedOf(after.owners, f, 2, 1), seen_small * 98 / 100);
  EXPECT_GT(ownedOf(after.owners, f, 1, 0), countPixels(f.visibleMask(0)) * 98 / 100);
  EXPECT_LT(ownedOf(after.owners, f, 1, 1), seen_small / 100);
  EXPECT_NEAR(after.segments[0].top.z(), 0.05, 0.003);
  EXPECT_NEAR(after.segments[1].top.z(), 0.09, 0.003);
  // The segment's full mask holds what it owns.
  EXPECT_TRUE(isSubset(after.segments[1].visible, after.segments[1].full));
  EXPECT_GT(countPixels(after.segments[1].full), countPixels(inst[1].full));
}
