#include <gtest/gtest.h>

#include "frames.h"
#include "pilepick/fusion/fusion.h"

using namespace pilepick;
using namespace pilepick::testing;

namespace {

std::size_t owned(const Image<std::uint16_t>& owners, std::uint16_t label) {
  std::size_t n = 0;
  for (const auto o : owners.data) n += o == label;
  return n;
}

// One instance whose full mask covers a flat box and, beyond a gap, a tall box nobody
// detected: the mask spills onto the tall box, whose top the instance then owns.
struct Spill {
  Frame frame;
  Instances instances;
  Image<std::uint16_t> owners;
};

Spill spill() {
  Spill s;
  s.frame = overheadFrame({boxBody(0.10, 0.08, 0.04, {-0.08, 0, 0.02}, 1),
                         boxBody(0.06, 0.06, 0.12, {0.10, 0, 0.06}, 2)});
  Instance inst;
  inst.class_id = 7;
  inst.full = s.frame.objects[0].full;
  for (std::size_t p = 0; p < inst.full.pixels(); ++p) inst.full.data[p] |= s.frame.objects[1].full.data[p];
  inst.box = boundingBox(inst.full);
  s.instances.push_back(inst);
  s.owners = assignSurfaces(depthOfCloud(s.frame.cloud), s.instances);
  return s;
}

}  // namespace

TEST(SizedParts, ASpillOntoASurfaceBeyondTheObjectsSizeLosesItsOwner) {
  Spill s = spill();
  const std::size_t flat = countPixels(s.frame.visibleMask(0)), tall = countPixels(s.frame.visibleMask(1));
  ASSERT_GT(flat, 500u);
  ASSERT_GT(tall, 500u);
  ASSERT_GT(owned(s.owners, 1), flat + tall / 2);  // the spill is owned before

  const std::size_t dropped = dropOversizedParts(s.owners, s.frame.cloud, s.instances, {{7, {0.10, 0.08, 0.04}}});
  EXPECT_GT(dropped, tall / 2);
  // What stays is the flat box's surface: every kept pixel is one the renderer saw of it.
  std::size_t kept_on_flat = 0;
  for (std::size_t p = 0; p < s.owners.pixels(); ++p) kept_on_flat += s.owners.data[p] == 1 && s.frame.visible.data[p] == 1;
  EXPECT_EQ(owned(s.owners, 1), kept_on_flat);
  EXPECT_GT(kept_on_flat, flat * 9 / 10);
}

TEST(SizedParts, AnObjectLargeEnoughForBothPartsKeepsThem) {
  Spill s = spill();
  const std::size_t before = owned(s.owners, 1);
  // Were it 0.35 m long, both surfaces could be its own.
  EXPECT_EQ(dropOversizedParts(s.owners, s.frame.cloud, s.instances, {{7, {0.35, 0.08, 0.12}}}), 0u);
  EXPECT_EQ(owned(s.owners, 1), before);
  // A class of unknown size keeps everything.
  EXPECT_EQ(dropOversizedParts(s.owners, s.frame.cloud, s.instances, {{8, {0.01, 0.01, 0.01}}}), 0u);
  EXPECT_EQ(owned(s.owners, 1), before);
}

TEST(SizedParts, ABarAcrossABoxLeavesBothHalvesToTheBox) {
  // The bar splits the box's top into two parts no surface joins; both lie within its size.
  const Frame f = overheadFrame({boxBody(0.16, 0.08, 0.04, {0, 0, 0.02}, 1),
                               boxBody(0.03, 0.20, 0.03, {0, 0, 0.055}, 2)});
  Instances inst = fullMasksOnly(f);
  ASSERT_EQ(inst.size(), 2u);
  inst[0].class_id = 1;
  inst[1].class_id = 2;
  Image<std::uint16_t> owners = assignSurfaces(depthOfCloud(f.cloud), inst);
  const std::size_t before = owned(owners, 1);
  const std::map<int, Eigen::Vector3d> sizes{{1, {0.16, 0.08, 0.04}}, {2, {0.03, 0.20, 0.03}}};
  EXPECT_EQ(dropOversizedParts(owners, f.cloud, inst, sizes), 0u);
  EXPECT_EQ(owned(owners, 1), before);
}

TEST(SizedParts, OwnersOfAnotherSizeAreRejected) {
  Spill s = spill();
  Image<std::uint16_t> small(10, 10, 1, 0);
  EXPECT_THROW(dropOversizedParts(small, s.frame.cloud, s.instances, {}), std::invalid_argument);
}
