#include <gtest/gtest.h>

#include "frames.h"
#include "pilepick/fusion/fusion.h"

using namespace pilepick;
using namespace pilepick::testing;

namespace {

// A flat box against the camera-facing side of a tall one: the flat box's top meets the
// tall box's side in a crease, with no step in depth.
Frame flatAgainstTall() {
  return overheadFrame({boxBody(0.10, 0.08, 0.04, {0.02, 0, 0.02}, 1),
                      boxBody(0.06, 0.08, 0.10, {-0.06, 0, 0.05}, 2)});
}

struct Count {
  std::size_t on_flat = 0, on_tall = 0;
};

Count ownedBy(const Image<std::uint16_t>& owners, const Frame& f, std::uint16_t label) {
  Count c;
  for (std::size_t p = 0; p < owners.pixels(); ++p)
    if (owners.data[p] == label) (f.visible.data[p] == 1 ? c.on_flat : c.on_tall) += 1;
  return c;
}

}  // namespace

TEST(OwnershipFringe, AnUnsureSpillOntoAnUndetectedNeighbourTakesNoneOfItsSurface) {
  const Frame f = flatAgainstTall();
  const std::size_t flat = countPixels(f.visibleMask(0)), tall = countPixels(f.visibleMask(1));
  ASSERT_GT(flat, 1000u);
  ASSERT_GT(tall, 1000u);
  // The flat box is detected with a full mask that spills over the whole tall box, sure
  // only of the flat box; the tall box is not detected.
  Instance inst;
  inst.full = f.objects[0].full;
  for (std::size_t p = 0; p < inst.full.pixels(); ++p) inst.full.data[p] |= f.objects[1].full.data[p];
  inst.box = boundingBox(inst.full);
  const Image<float> depth = depthOfCloud(f.cloud);

  const Count unsure = ownedBy(assignSurfaces(depth, {inst}), f, 1);
  EXPECT_GT(unsure.on_tall, tall / 2);  // all of the mask taken as sure: the spill is owned

  inst.sure = f.objects[0].full;
  const Count sure = ownedBy(assignSurfaces(depth, {inst}), f, 1);
  EXPECT_LT(sure.on_tall, tall / 20);  // at most the row of pixels along the crease
  EXPECT_GT(sure.on_flat, flat * 95 / 100);
}

TEST(OwnershipFringe, TheUnsureEdgeOfAnObjectsOwnSurfaceIsItsOwn) {
  const Frame f = flatAgainstTall();
  Instances inst = fullMasksOnly(f);
  ASSERT_EQ(inst.size(), 2u);
  for (auto& i : inst) i.sure = shaved(i.full, 6);
  const Image<std::uint16_t> owners = assignSurfaces(depthOfCloud(f.cloud), inst);
  for (int k = 0; k < 2; ++k) {
    const Mask truth = f.visibleMask(k);
    std::size_t agree = 0;
    for (std::size_t p = 0; p < owners.pixels(); ++p) agree += truth.data[p] && owners.data[p] == k + 1;
    EXPECT_GT(agree, countPixels(truth) * 95 / 100) << k;
  }
}

TEST(OwnershipFringe, ASureMaskOfAnotherSizeIsRejected) {
  const Frame f = flatAgainstTall();
  Instances inst = fullMasksOnly(f);
  inst[0].sure = Mask(10, 10, 1, 0);
  EXPECT_THROW(assignSurfaces(depthOfCloud(f.cloud), inst), std::invalid_argument);
}
