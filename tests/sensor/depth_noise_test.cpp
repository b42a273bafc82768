#include <cmath>

#include <gtest/gtest.h>

#include "pilepick/sensor/depth_noise.h"

using namespace pilepick;

namespace {
Image<float> flat(float z) { return Image<float>(200, 150, 1, z); }
}  // namespace

TEST(DepthNoise, AxialSigmaGrowsWithDepthAsTheModelSays) {
  DepthNoise n;
  n.enabled = true;
  n.lateral_px = 0;  // a flat plane: lateral jitter changes nothing anyway
  n.seed = 3;
  for (float z : {0.6f, 1.2f}) {
    const Image<float> noisy = applyDepthNoise(flat(z), n);
    double sum = 0, sq = 0;
    for (float d : noisy.data) {
      sum += d - z;
      sq += (d - z) * (d - z);
    }
    const double count = static_cast<double>(noisy.data.size());
    const double sigma = std::sqrt(sq / count - std::pow(sum / count, 2));
    const double model = n.axial_a + n.axial_b * (z - n.axial_z0) * (z - n.axial_z0);
    EXPECT_NEAR(sigma / model, 1.0, 0.05) << z;
    EXPECT_NEAR(sum / count, 0.0, 0.1 * model);
  }
}

TEST(DepthNoise, SeededAndDeterministic) {
  DepthNoise n;
  n.enabled = true;
  n.seed = 1;
  const Image<float> a = applyDepthNoise(flat(0.8f), n), b = applyDepthNoise(flat(0.8f), n);
  EXPECT_EQ(a.data, b.data);
  n.seed = 2;
  EXPECT_NE(applyDepthNoise(flat(0.8f), n).data, a.data);
}

TEST(DepthNoise, DropsPixelsOnDepthEdgesOnly) {
  Image<float> step = flat(0.8f);
  for (int v = 0; v < step.height; ++v)
    for (int u = 100; u < step.width; ++u) step.at(u, v) = 0.6f;  // a 20 cm step at u = 100
  DepthNoise n;
  n.enabled = true;
  n.lateral_px = 0;
  n.edge_dropout = 1.0;
  const Image<float> noisy = applyDepthNoise(step, n);
  for (int v = 0; v < step.height; ++v) {
    EXPECT_TRUE(std::isnan(noisy.at(99, v)));
    EXPECT_TRUE(std::isnan(noisy.at(100, v)));
    EXPECT_FALSE(std::isnan(noisy.at(50, v)));
    EXPECT_FALSE(std::isnan(noisy.at(150, v)));
  }
}
