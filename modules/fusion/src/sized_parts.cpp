#include "pilepick/fusion/sized_parts.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

namespace pilepick {
namespace {

Eigen::Vector3f pointAt(const Image<float>& cloud, std::size_t p) {
  return {cloud.data[3 * p], cloud.data[3 * p + 1], cloud.data[3 * p + 2]};
}

std::size_t root(std::vector<std::uint32_t>& parent, std::size_t a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

// Every k-th point of a part, so the pairwise test costs the same for any part size.
std::vector<Eigen::Vector3f> sample(const Image<float>& cloud, const std::vector<std::size_t>& pixels, int most) {
  std::vector<Eigen::Vector3f> out;
  const std::size_t step = std::max<std::size_t>(1, pixels.size() / static_cast<std::size_t>(std::max(1, most)));
  for (std::size_t k = 0; k < pixels.size(); k += step) out.push_back(pointAt(cloud, pixels[k]));
  return out;
}

double farthest(const std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b) {
  double d = 0;
  for (const auto& p : a)
    for (const auto& q : b) d = std::max(d, static_cast<double>((p - q).squaredNorm()));
  return std::sqrt(d);
}

}  // namespace

std::size_t dropOversizedParts(Image<std::uint16_t>& owners, const Image<float>& cloud, const Instances& instances,
                               const std::map<int, Eigen::Vector3d>& class_size, const SizedPartsConfig& config) {
  if (cloud.channels != 3 || owners.width != cloud.width || owners.height != cloud.height)
    throw std::invalid_argument("dropOversizedParts: the owner map and the cloud differ in size");
  const int W = owners.width, H = owners.height;
  const std::size_t N = owners.pixels();
  std::vector<double> limit(instances.size(), -1);
  bool any = false;
  for (std::size_t i = 0; i < instances.size(); ++i)
    if (const auto s = class_size.find(instances[i].class_id); s != class_size.end()) {
      limit[i] = s->second.norm() + config.slack;
      any = true;
    }
  if (!any) return 0;

  std::vector<std::vector<std::size_t>> pixels(instances.size());
  for (std::size_t p = 0; p < N; ++p) {
    const std::uint16_t o = owners.data[p];
    if (o && o <= instances.size() && limit[o - 1] >= 0 && std::isfinite(cloud.data[3 * p + 2])) pixels[o - 1].push_back(p);
  }
  const double gap2 = config.max_gap * config.max_gap;
  std::vector<std::vector<std::vector<std::size_t>>> parts(instances.size());
  for (std::size_t i = 0; i < instances.size(); ++i) {
    const auto& mine = pixels[i];
    if (mine.size() < 2) continue;
    // Most objects fit whole (their points' bounding box is no wider): nothing to split.
    Eigen::AlignedBox3f extent;
    for (const std::size_t p : mine) extent.extend(pointAt(cloud, p));
    if (extent.diagonal().norm() <= limit[i]) continue;
    // Parts: union-find over the instance's pixels, each joined to its right and lower
    // neighbours of the same owner when their points lie close.
    std::vector<std::uint32_t> parent(mine.size());
    std::iota(parent.begin(), parent.end(), 0u);
    auto indexOf = [&](std::size_t p) -> std::int64_t {
      const auto it = std::lower_bound(mine.begin(), mine.end(), p);
      return it != mine.end() && *it == p ? it - mine.begin() : -1;
    };
    for (std::size_t k = 0; k < mine.size(); ++k) {
      const std::size_t p = mine[k];
      const int u = static_cast<int>(p % W), v = static_cast<int>(p / W);
      for (const std::int64_t q : {u + 1 < W ? (k + 1 < mine.size() && mine[k + 1] == p + 1 ? std::int64_t(k + 1) : -1) : -1,
                                   v + 1 < H ? indexOf(p + W) : -1}) {
        if (q < 0 || (pointAt(cloud, p) - pointAt(cloud, mine[q])).squaredNorm() > gap2) continue;
        const std::size_t a = root(parent, k), b = root(parent, static_cast<std::size_t>(q));
        if (a != b) parent[std::max(a, b)] = static_cast<std::uint32_t>(std::min(a, b));
      }
    }
    std::vector<std::int32_t> part_of(mine.size(), -1);
    for (std::size_t k = 0; k < mine.size(); ++k) {
      const std::size_t r = root(parent, k);
      if (part_of[r] < 0) {
        part_of[r] = static_cast<std::int32_t>(parts[i].size());
        parts[i].emplace_back();
      }
      parts[i][part_of[r]].push_back(mine[k]);
    }
  }

  std::size_t dropped = 0;
  for (std::size_t i = 0; i < instances.size(); ++i) {
    auto& split = parts[i];
    if (split.size() < 2) continue;
    // Largest first; equal sizes by first pixel, so the result does not depend on order.
    std::sort(split.begin(), split.end(), [](const auto& a, const auto& b) {
      return a.size() != b.size() ? a.size() > b.size() : a.front() < b.front();
    });
    std::vector<Eigen::Vector3f> kept = sample(cloud, split.front(), config.samples);
    for (std::size_t k = 1; k < split.size(); ++k) {
      const std::vector<Eigen::Vector3f> part = sample(cloud, split[k], config.samples);
      if (farthest(part, kept) <= limit[i] && farthest(part, part) <= limit[i]) {
        // A few points of each kept part stand for it: the test stays cheap however many.
        for (std::size_t s = 0; s < part.size(); s += std::max<std::size_t>(1, part.size() / 16)) kept.push_back(part[s]);
        continue;
      }
      for (const std::size_t p : split[k]) owners.data[p] = 0;
      dropped += split[k].size();
    }
  }
  return dropped;
}

}  // namespace pilepick
