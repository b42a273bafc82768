#include "pilepick/sensor/depth_noise.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "pilepick/core/random.h"

namespace pilepick {
namespace {

// Draw k of one pixel: hashed from (seed, pixel), so the order of pixels is irrelevant.
double uniform(std::uint64_t seed, std::size_t pixel, int k) { return unitFromHash(seedFor(seed, pixel * 8 + k)); }

double gaussian(std::uint64_t seed, std::size_t pixel, int k) {
  return std::sqrt(-2 * std::log(uniform(seed, pixel, k))) * std::cos(2 * M_PI * uniform(seed, pixel, k + 1));
}

}  // namespace

Image<float> applyDepthNoise(const Image<float>& depth, const DepthNoise& noise) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Image<float> out(depth.width, depth.height, 1, nan);
  const int w = depth.width, h = depth.height;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      // Dropout where the surface jumps: structured light and stereo lose these pixels.
      const float z0 = depth.data[i];
      bool edge = false;
      for (const auto& [du, dv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int uu = u + du, vv = v + dv;
        if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
        const float zn = depth.at(uu, vv);
        if (std::isnan(zn) != std::isnan(z0) || std::abs(zn - z0) > noise.edge_threshold) edge = true;
      }
      if (edge && uniform(noise.seed, i, 0) < noise.edge_dropout) continue;
      // Lateral jitter: the return comes from a neighbouring ray.
      const int su = std::clamp(u + static_cast<int>(std::lround(noise.lateral_px * gaussian(noise.seed, i, 1))), 0, w - 1);
      const int sv = std::clamp(v + static_cast<int>(std::lround(noise.lateral_px * gaussian(noise.seed, i, 3))), 0, h - 1);
      const float z = depth.at(su, sv);
      if (std::isnan(z)) continue;
      const double sigma = noise.axial_a + noise.axial_b * (z - noise.axial_z0) * (z - noise.axial_z0);
      out.data[i] = static_cast<float>(z + sigma * gaussian(noise.seed, i, 5));
    }
  return out;
}

}  // namespace pilepick
