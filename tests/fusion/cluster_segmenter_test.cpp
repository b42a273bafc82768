#include <gtest/gtest.h>

#include "frames.h"
#include "pilepick/fusion/cluster_segmenter.h"

using namespace pilepick;
using namespace pilepick::testing;

TEST(ClusterSegmenter, FindsSeparateObjectsOnTheFloor) {
  // Two boxes 6 cm apart on a large floor plate.
  const Frame f = overheadFrame({boxBody(1.0, 1.0, 0.02, {0, 0, -0.01}, 1),
                               boxBody(0.08, 0.06, 0.05, {-0.07, 0, 0.025}, 2),
                               boxBody(0.06, 0.06, 0.10, {0.05, 0.02, 0.05}, 3)});
  const Instances found = clusterInstances(f.cloud, f.camera);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_GE(countPixels(found[0].full), countPixels(found[1].full));  // largest first
  for (std::size_t k = 0; k < 2; ++k) {
    double best = 0;
    for (int object : {1, 2}) {
      const Mask truth = f.visibleMask(object);
      std::size_t inter = 0, uni = 0;
      for (std::size_t p = 0; p < truth.pixels(); ++p) {
        inter += truth.data[p] && found[k].full.data[p];
        uni += truth.data[p] || found[k].full.data[p];
      }
      best = std::max(best, static_cast<double>(inter) / uni);
    }
    // The bottom 12 mm of each box's sides counts as floor.
    EXPECT_GT(best, 0.8) << k;
    EXPECT_EQ(found[k].class_id, 0);
    EXPECT_TRUE(isSubset(found[k].visible, found[k].full));
  }
}

TEST(ClusterSegmenter, ARegionKeepsOnlyWhatIsInside) {
  const Frame f = overheadFrame({boxBody(1.0, 1.0, 0.02, {0, 0, -0.01}, 1),
                               boxBody(0.08, 0.06, 0.05, {-0.07, 0, 0.025}, 2),
                               boxBody(0.06, 0.06, 0.10, {0.05, 0.02, 0.05}, 3)});
  ClusterConfig cfg;
  OrientedBox region;
  region.center = {-0.1, 0, 0.1};
  region.size = {0.15, 0.3, 0.25};
  cfg.region = region;
  const Instances found = clusterInstances(f.cloud, f.camera, cfg);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_GT(countPixels(found[0].full), 1000u);
}

TEST(ClusterSegmenter, NothingButNaNsGivesNothing) {
  Image<float> cloud(64, 48, 3, NAN);
  EXPECT_TRUE(clusterInstances(cloud, CameraModel{}).empty());
}
