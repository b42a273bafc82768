#include <cmath>

#include <gtest/gtest.h>

#include "frames.h"
#include "pilepick/fusion/fusion.h"

using namespace pilepick;
using namespace pilepick::testing;

namespace {

// A small box (0.10 x 0.08 x 0.04) lying on a large one (0.20 x 0.15 x 0.05) on the floor.
Frame boxOnBox() {
  return overheadFrame({boxBody(0.20, 0.15, 0.05, {0, 0, 0.025}, 1),
                      boxBody(0.10, 0.08, 0.04, {0.02, 0.01, 0.07}, 2)});
}

// Mean of the world points whose renderer-visible owner is object `i`.
Eigen::Vector3d trueVisibleCentroid(const Frame& f, int i) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::size_t p = 0; p < f.visible.pixels(); ++p)
    if (f.visible.data[p] == i + 1 && std::isfinite(f.cloud.data[3 * p + 2])) {
      sum += f.camera.pose * Eigen::Vector3d(f.cloud.data[3 * p], f.cloud.data[3 * p + 1], f.cloud.data[3 * p + 2]);
      ++n;
    }
  return sum / n;
}

}  // namespace

TEST(Fusion, BoxOnBoxGivesExactlyTopOverBottom) {
  const Frame f = boxOnBox();
  const Instances inst = fullMasksOnly(f);
  ASSERT_EQ(inst.size(), 2u);
  const Fusion out = fuse(f.cloud, f.camera, inst, {});
  ASSERT_EQ(out.graph.edges.size(), 1u);
  const OcclusionEdge& e = out.graph.edges[0];
  EXPECT_EQ(e.occluder, 1);
  EXPECT_EQ(e.occludee, 0);
  EXPECT_FALSE(e.ambiguous);
  EXPECT_EQ(e.occludee_front_px, 0);
  EXPECT_NEAR(e.depth_gap, 0.04, 0.005);  // the top box's thickness
  EXPECT_TRUE(out.graph.uncovered(1));
  EXPECT_FALSE(out.graph.uncovered(0));

  // Tops: the upper faces at z = 0.09 and 0.05; centroids as the renderer's visible points.
  EXPECT_NEAR(out.segments[1].top.z(), 0.09, 0.002);
  EXPECT_NEAR(out.segments[0].top.z(), 0.05, 0.002);
  for (int i = 0; i < 2; ++i)
    EXPECT_LT((out.segments[i].centroid - trueVisibleCentroid(f, i)).norm(), 0.002) << i;
  // The top box's footprint: its full box spans 0.10 x 0.08 around (0.02, 0.01).
  const OrientedBox& fb = out.segments[1].full_box;
  EXPECT_NEAR(fb.center.x(), 0.02, 0.004);
  EXPECT_NEAR(fb.center.y(), 0.01, 0.004);
  EXPECT_NEAR(std::max(fb.size.x(), fb.size.y()), 0.10, 0.006);
  EXPECT_NEAR(std::min(fb.size.x(), fb.size.y()), 0.08, 0.006);
  // Normals of the top face point up.
  EXPECT_GT(out.segments[1].normal.z(), 0.95);
  // The bottom box's full mask is hidden in part; the top one's not at all.
  EXPECT_GT(out.segments[0].hidden_fraction, 0.15);
  EXPECT_LT(out.segments[1].hidden_fraction, 0.01);
}

TEST(Fusion, OwnershipOfOverlapsAgreesWithTheRenderer) {
  const Frame f = demoFrame();
  std::vector<int> index_of;
  const Instances inst = fullMasksOnly(f, &index_of);
  const Image<std::uint16_t> owners = assignSurfaces(depthOfCloud(f.cloud), inst);
  std::size_t overlap = 0, agree = 0;
  for (std::size_t p = 0; p < owners.pixels(); ++p) {
    int covering = 0;
    for (const auto& i : inst) covering += i.full.data[p];
    if (covering < 2 || !std::isfinite(f.depth.data[p])) continue;
    ++overlap;
    if (owners.data[p] && index_of[owners.data[p] - 1u] + 1 == f.visible.data[p]) ++agree;
  }
  ASSERT_GT(overlap, 2000u);
  EXPECT_GE(static_cast<double>(agree) / overlap, 0.99) << agree << " of " << overlap;
}

TEST(Fusion, AnObjectInsideOthersSilhouettesOwnsItsSurface) {
  // A thin plank bridging two touching boxes, its low end resting on the left one: every
  // pixel of it is also theirs, and its surface runs on from the left box's top without a
  // step, so only its raised contour can tell that the surface there is its own.
  const double tilt = 8 * M_PI / 180, length = 0.13, thick = 0.003;
  Body plank = boxBody(length, 0.04, thick, Eigen::Vector3d::Zero(), 3);
  plank.pose = Eigen::Translation3d(-0.045 + 0.5 * length * std::cos(tilt), 0,
                                    0.05 + 0.5 * length * std::sin(tilt) + 0.5 * thick * std::cos(tilt)) *
               Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitY());
  plank.mesh = transformed(shapes::box(length, 0.04, thick), plank.pose);
  const Frame f = overheadFrame({boxBody(0.10, 0.15, 0.05, {-0.05, 0, 0.025}, 1),
                               boxBody(0.10, 0.15, 0.05, {0.05, 0, 0.025}, 2), plank});
  const Instances inst = fullMasksOnly(f);
  ASSERT_EQ(inst.size(), 3u);
  std::size_t exclusive = 0;
  for (std::size_t p = 0; p < f.visible.pixels(); ++p) exclusive += inst[2].full.data[p] && !inst[0].full.data[p] && !inst[1].full.data[p];
  ASSERT_EQ(exclusive, 0u);
  const Image<std::uint16_t> owners = assignSurfaces(depthOfCloud(f.cloud), inst);
  std::size_t seen = 0, owned = 0;
  for (std::size_t p = 0; p < owners.pixels(); ++p)
    if (f.visible.data[p] == 3) {
      ++seen;
      owned += owners.data[p] == 3;
    }
  ASSERT_GT(seen, 500u);
  EXPECT_GE(static_cast<double>(owned) / seen, 0.95) << owned << " of " << seen;
  const Fusion out = fuse(f.cloud, f.camera, inst, {});
  EXPECT_TRUE(out.graph.uncovered(2));
  EXPECT_FALSE(out.graph.uncovered(0));
  EXPECT_FALSE(out.graph.uncovered(1));
}

TEST(Fusion, VisibleMasksAreTakenAsGiven) {
  const Frame f = boxOnBox();
  Instances inst = fullMasksOnly(f);
  for (std::size_t i = 0; i < inst.size(); ++i) inst[i].visible = f.visibleMask(i);
  const Image<std::uint16_t> owners = assignSurfaces(depthOfCloud(f.cloud), inst);
  for (std::size_t p = 0; p < owners.pixels(); ++p) {
    if (std::isfinite(f.depth.data[p]) && f.visible.data[p]) {
      ASSERT_EQ(owners.data[p], f.visible.data[p]) << p;
    }
  }
}

TEST(Fusion, AnEmptyMaskGivesAHiddenSegmentAndNoEdge) {
  const Frame f = boxOnBox();
  Instances inst = fullMasksOnly(f);
  Instance empty;
  empty.full = Mask(f.depth.width, f.depth.height, 1, 0);
  inst.push_back(empty);
  const Fusion out = fuse(f.cloud, f.camera, inst, {{0, "object"}});
  ASSERT_EQ(out.segments.size(), 3u);
  EXPECT_TRUE(out.segments[2].hidden());
  EXPECT_EQ(out.segments[2].class_name, "object");
  for (const auto& e : out.graph.edges) EXPECT_NE(e.occludee, 2);
}

TEST(Fusion, ACloudOfOnlyNaNsGivesHiddenSegmentsWithoutCrashing) {
  const Frame f = boxOnBox();
  Image<float> nan_cloud(f.cloud.width, f.cloud.height, 3, NAN);
  const Fusion out = fuse(nan_cloud, f.camera, fullMasksOnly(f), {});
  for (const auto& s : out.segments) EXPECT_TRUE(s.hidden());
  EXPECT_TRUE(out.graph.edges.empty());
}

TEST(Fusion, MasksOfAnotherSizeAndUnorganizedCloudsAreRejected) {
  const Frame f = boxOnBox();
  Instances inst = fullMasksOnly(f);
  inst[0].full = Mask(320, 240, 1, 1);
  EXPECT_THROW(fuse(f.cloud, f.camera, inst, {}), std::invalid_argument);
  Image<float> row(f.cloud.width * f.cloud.height, 1, 3, 0.5f);
  EXPECT_THROW(fuse(row, f.camera, fullMasksOnly(f), {}), std::invalid_argument);
}

TEST(Fusion, FlyingPixelsAreRemovedAsOutliers) {
  Frame f = boxOnBox();
  const Instances inst = fullMasksOnly(f);
  // Push a few pixels of the top box 5 cm towards the camera, as a sensor's mixed pixels do.
  int moved = 0;
  for (std::size_t p = 0; p < f.visible.pixels() && moved < 5; p += 997)
    if (f.visible.data[p] == 2) {
      for (int c = 0; c < 3; ++c) f.cloud.data[3 * p + c] *= 0.92f;
      ++moved;
    }
  ASSERT_GT(moved, 0);
  // Those pixels leave the surface, so ownership makes them their own islands or drops
  // them; either way the top stays on the real face.
  const Fusion out = fuse(f.cloud, f.camera, inst, {});
  EXPECT_NEAR(out.segments[1].top.z(), 0.09, 0.002);
}

TEST(Fusion, AMaskSpillingOntoItsNeighbourIsNoOcclusionWithAMargin) {
  // Two boxes side by side, not touching; the left one's mask grows 2 px into the right
  // one, as a learned mask's edge does.
  const Frame f = overheadFrame({boxBody(0.08, 0.08, 0.04, {-0.05, 0, 0.02}, 1),
                               boxBody(0.08, 0.08, 0.04, {0.05, 0, 0.02}, 2)});
  Instances inst = fullMasksOnly(f);
  ASSERT_EQ(inst.size(), 2u);
  const Mask left = inst[0].full;
  for (int v = 0; v < left.height; ++v)
    for (int u = 0; u < left.width; ++u)
      for (int d = 1; d <= 40 && u + d < left.width; ++d)
        if (left.at(u, v) && !left.at(u + 1, v)) {
          if (d <= 2 || !inst[1].full.at(u + d, v)) continue;
          for (int k = 1; k <= d + 2 && u + k < left.width; ++k) inst[0].full.at(u + k, v) = 1;
          break;
        }
  const Image<float> depth = depthOfCloud(f.cloud);
  const Image<std::uint16_t> owners = assignSurfaces(depth, inst);
  EXPECT_FALSE(buildOcclusionGraph(depth, inst, owners).edges.empty()) << "the spill reads as an occlusion";
  OcclusionConfig margin;
  margin.mask_margin_px = 3;
  EXPECT_TRUE(buildOcclusionGraph(depth, inst, owners, margin).edges.empty());
}

// A low box beside a tall one that hides its side from the camera: the rays through the
// hidden side cross the low box's top height over the tall box. With the class's least
// height known, those rays drop out of the footprint, which then ends at the box's edge.
TEST(Fusion, FullBoxFootprintEndsAtTheSideATallerNeighbourHides) {
  const Frame f = overheadFrame({boxBody(0.10, 0.08, 0.06, {0.15, 0, 0.03}, 1),
                               boxBody(0.06, 0.08, 0.16, {0.07, 0, 0.08}, 2)});
  Instances inst = fullMasksOnly(f);
  ASSERT_EQ(inst.size(), 2u);
  inst[0].class_id = 7;
  auto nearEdge = [](const OrientedBox& b) {  // smallest x of the box's footprint
    return b.center.x() - 0.5 * (std::abs(b.rotation.toRotationMatrix()(0, 0)) * b.size.x() +
                                 std::abs(b.rotation.toRotationMatrix()(0, 1)) * b.size.y());
  };
  FusionConfig config;
  config.segments.support_height = 0.0;
  const double grazing = nearEdge(fuse(f.cloud, f.camera, inst, {}, config).segments[0].full_box);
  config.segments.class_size[7] = {0.10, 0.06, 0.06};
  const OrientedBox exact = fuse(f.cloud, f.camera, inst, {}, config).segments[0].full_box;
  EXPECT_LT(grazing, 0.096);  // the top-height rays reach over the tall box
  EXPECT_NEAR(nearEdge(exact), 0.10, 0.002);
  EXPECT_NEAR(std::max(exact.size.x(), exact.size.y()), 0.10, 0.004);
}

// A full mask that spreads far over the neighbours (a loose learned mask) must not make the
// object larger than its class: the full box is cut to the class's size around what is seen.
TEST(Fusion, FullBoxFootprintIsNoLargerThanTheClass) {
  const Frame f = boxOnBox();
  Instances inst = fullMasksOnly(f);
  ASSERT_EQ(inst.size(), 2u);
  inst[1].class_id = 5;
  // Spread the top box's mask 30 px on every side, over the large box.
  Mask spread = inst[1].full;
  const PixelBox bb = boundingBox(inst[1].full);
  for (int v = std::max(0, bb.y - 30); v < std::min(spread.height, bb.y + bb.height + 30); ++v)
    for (int u = std::max(0, bb.x - 30); u < std::min(spread.width, bb.x + bb.width + 30); ++u) spread.at(u, v) = 1;
  inst[1].full = spread;
  FusionConfig config;
  config.segments.support_height = 0.0;
  const OrientedBox loose = fuse(f.cloud, f.camera, inst, {}, config).segments[1].full_box;
  EXPECT_GT(std::max(loose.size.x(), loose.size.y()), 0.13) << "the spread mask widens the box";

  config.segments.class_size[5] = {0.04, 0.10, 0.08};
  const OrientedBox b = fuse(f.cloud, f.camera, inst, {}, config).segments[1].full_box;
  EXPECT_LE(std::max(b.size.x(), b.size.y()), 0.10 + config.segments.size_slack + 1e-9);
  EXPECT_LE(std::min(b.size.x(), b.size.y()), 0.08 + config.segments.size_slack + 1e-9);
  // It keeps the box's own seen surface inside (not the large box's, which the spread
  // mask took in part).
  OrientedBox grown = b;
  grown.size += Eigen::Vector3d(0.004, 0.004, 0.01);
  int outside = 0;
  for (std::size_t p = 0; p < f.visible.pixels(); ++p)
    if (f.visible.data[p] == 2 && std::isfinite(f.cloud.data[3 * p + 2]))
      outside += !grown.contains(f.camera.pose * Eigen::Vector3d(f.cloud.data[3 * p], f.cloud.data[3 * p + 1], f.cloud.data[3 * p + 2]));
  EXPECT_EQ(outside, 0);
  EXPECT_NEAR(b.center.x(), 0.02, 0.01);
  EXPECT_NEAR(b.center.y(), 0.01, 0.01);
}

// An overlap A seems to win, beside which B's own surface lies nearer the camera than A's:
// B cannot lie under A. Less than `ambiguous_gap` nearer is depth noise, or a rim beside
// what rests inside it (a cup in a bowl), and keeps the edge.
TEST(Fusion, AnOccludeeSeenInFrontOfItsOccluderBesideTheOverlapIsNoOcclusion) {
  auto edgesWith = [](double nearer) {
    const int W = 40, H = 20;
    Image<float> depth(W, H, 1, 1.0f);
    Image<std::uint16_t> owners(W, H, 1, 0);
    Instances inst(2);
    for (auto& i : inst) i.full = Mask(W, H, 1, 0);
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        if (u < 24) inst[0].full.at(u, v) = 1;   // A: left, up to the overlap's end
        if (u >= 16) inst[1].full.at(u, v) = 1;  // B: right, from the overlap's start
        owners.at(u, v) = u < 24 ? 1 : 2;        // A's surface over the overlap
        if (u >= 24) depth.at(u, v) = static_cast<float>(1.0 - nearer);
      }
    return buildOcclusionGraph(depth, inst, owners).edges.size();
  };
  EXPECT_EQ(edgesWith(0.007), 1u);
  EXPECT_EQ(edgesWith(-0.03), 1u);  // B lower beside it: the usual occlusion
  EXPECT_EQ(edgesWith(0.015), 0u);
}
