#include "pilepick/fusion/segment_builder.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "pilepick/fusion/principal_box.h"

namespace pilepick {
namespace {

Eigen::Vector3f cloudPoint(const Image<float>& cloud, std::size_t p) {
  return {cloud.data[3 * p], cloud.data[3 * p + 1], cloud.data[3 * p + 2]};
}

/// Pixels kept after statistical outlier removal over the organized neighbourhood.
std::vector<std::size_t> inliers(const Image<float>& cloud, const Image<std::uint16_t>& owners, std::uint16_t label,
                                 const std::vector<std::size_t>& pixels, const SegmentConfig& cfg) {
  const int W = cloud.width, H = cloud.height, s = cfg.neighbour_step;
  std::vector<double> mean_dist(pixels.size(), -1);
  for (std::size_t k = 0; k < pixels.size(); ++k) {
    const std::size_t p = pixels[k];
    const int u = static_cast<int>(p % W), v = static_cast<int>(p / W);
    const Eigen::Vector3f x = cloudPoint(cloud, p);
    double sum = 0;
    int n = 0;
    for (int dv = -s; dv <= s; dv += s)
      for (int du = -s; du <= s; du += s) {
        const int nu = u + du, nv = v + dv;
        if ((du == 0 && dv == 0) || nu < 0 || nv < 0 || nu >= W || nv >= H) continue;
        const std::size_t q = static_cast<std::size_t>(nv) * W + nu;
        if (owners.data[q] != label) continue;
        sum += (cloudPoint(cloud, q) - x).norm();
        ++n;
      }
    if (n > 0) mean_dist[k] = sum / n;
  }
  double mean = 0, sq = 0;
  int n = 0;
  for (const double d : mean_dist)
    if (d >= 0) {
      mean += d;
      sq += d * d;
      ++n;
    }
  std::vector<std::size_t> kept;
  if (n == 0) return kept;
  mean /= n;
  const double sigma = std::sqrt(std::max(0.0, sq / n - mean * mean));
  const double limit = mean + cfg.outlier_std * sigma;
  for (std::size_t k = 0; k < pixels.size(); ++k)
    if (mean_dist[k] >= 0 && mean_dist[k] <= limit) kept.push_back(pixels[k]);
  return kept;
}

/// Normal from the image neighbours of the same owner (camera frame), facing the camera.
Eigen::Vector3f organizedNormal(const Image<float>& cloud, const Image<std::uint16_t>& owners, std::uint16_t label,
                                std::size_t p, int s) {
  const int W = cloud.width, H = cloud.height;
  const int u = static_cast<int>(p % W), v = static_cast<int>(p / W);
  auto at = [&](int nu, int nv, Eigen::Vector3f& out) {
    if (nu < 0 || nv < 0 || nu >= W || nv >= H) return false;
    const std::size_t q = static_cast<std::size_t>(nv) * W + nu;
    if (owners.data[q] != label) return false;
    out = cloudPoint(cloud, q);
    return true;
  };
  const Eigen::Vector3f x = cloudPoint(cloud, p);
  Eigen::Vector3f a, b, c, d;
  const bool ra = at(u + s, v, a), la = at(u - s, v, b), da = at(u, v + s, c), ua = at(u, v - s, d);
  Eigen::Vector3f horizontal = Eigen::Vector3f::Zero(), vertical = Eigen::Vector3f::Zero();
  if (ra || la) horizontal = (ra ? a : x) - (la ? b : x);
  if (da || ua) vertical = (da ? c : x) - (ua ? d : x);
  Eigen::Vector3f n = horizontal.cross(vertical);
  if (n.norm() < 1e-12f) n = -x;  // no neighbours: face the camera
  n.normalize();
  if (n.dot(x) > 0) n = -n;
  return n;
}

/// Where the ray of pixel (u, v) meets the horizontal world plane z = height.
bool rayAtHeight(const CameraModel& camera, int u, int v, double height, Eigen::Vector3f& out) {
  const Eigen::Vector3d dir = camera.pose.linear() * Eigen::Vector3d((u - camera.cx) / camera.fx,
                                                                     (v - camera.cy) / camera.fy, 1.0);
  const Eigen::Vector3d origin = camera.pose.translation();
  if (std::abs(dir.z()) < 1e-9) return false;
  const double t = (height - origin.z()) / dir.z();
  if (t <= 0) return false;
  out = (origin + t * dir).cast<float>();
  return true;
}

}  // namespace

Segments buildSegments(const Image<float>& cloud, const CameraModel& camera, const Instances& instances,
                       const Image<std::uint16_t>& owners, const std::map<int, std::string>& class_names,
                       const SegmentConfig& config) {
  if (cloud.channels != 3 || owners.width != cloud.width || owners.height != cloud.height)
    throw std::invalid_argument("buildSegments: the owner map and the cloud differ in size");
  const int W = cloud.width;
  const std::size_t N = cloud.pixels();
  std::vector<std::vector<std::size_t>> pixels(instances.size());
  for (std::size_t p = 0; p < N; ++p)
    if (owners.data[p] && std::isfinite(cloud.data[3 * p + 2])) pixels[owners.data[p] - 1u].push_back(p);

  const Eigen::Matrix3f rot = camera.pose.linear().cast<float>();
  const Eigen::Vector3f trans = camera.pose.translation().cast<float>();
  Segments segments(instances.size());
  auto build = [&](std::size_t i) {
    const Instance& inst = instances[i];
    Segment& seg = segments[i];
    const auto label = static_cast<std::uint16_t>(i + 1);
    seg.instance = static_cast<int>(i);
    seg.class_id = inst.class_id;
    const auto name = class_names.find(inst.class_id);
    seg.class_name = name != class_names.end() ? name->second : "object";
    seg.score = inst.score;
    seg.full = inst.full;
    seg.visible = Mask(inst.full.width, inst.full.height, 1, 0);
    for (const std::size_t p : pixels[i]) seg.visible.data[p] = 1;
    const PixelBox box = boundingBox(inst.full);
    auto forEachFullPixel = [&](auto&& f) {
      for (int v = box.y; v < box.y + box.height; ++v)
        for (int u = box.x; u < box.x + box.width; ++u) {
          const std::size_t p = static_cast<std::size_t>(v) * W + u;
          if (inst.full.data[p]) f(u, v, p);
        }
    };

    const std::vector<std::size_t> kept = inliers(cloud, owners, label, pixels[i], config);
    seg.points.reserve(kept.size());
    seg.normals.reserve(kept.size());
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), normal_sum = Eigen::Vector3d::Zero();
    for (const std::size_t p : kept) {
      const Eigen::Vector3f world = rot * cloudPoint(cloud, p) + trans;
      const Eigen::Vector3f n = rot * organizedNormal(cloud, owners, label, p, config.neighbour_step);
      seg.points.push_back(world);
      seg.normals.push_back(n);
      sum += world.cast<double>();
      normal_sum += n.cast<double>();
      if (seg.points.size() == 1 || world.z() > seg.top.z()) seg.top = world.cast<double>();
    }
    std::size_t full_px = 0;
    forEachFullPixel([&](int, int, std::size_t) { ++full_px; });
    seg.hidden_fraction = full_px ? 1.0 - static_cast<double>(pixels[i].size()) / full_px : 1.0;

    double top_height = 0, bottom = 0;
    if (!seg.points.empty()) {
      seg.centroid = sum / static_cast<double>(seg.points.size());
      if (normal_sum.norm() > 1e-9) seg.normal = normal_sum.normalized();
      seg.box = principalBox(seg.points);
      top_height = seg.top.z();
      bottom = top_height;
      for (const auto& p : seg.points) bottom = std::min<double>(bottom, p.z());
    } else {
      // Seen through its mask only: it lies below the surfaces observed over that mask.
      std::vector<float> heights;
      forEachFullPixel([&](int, int, std::size_t p) {
        if (std::isfinite(cloud.data[3 * p + 2])) heights.push_back((rot * cloudPoint(cloud, p) + trans).z());
      });
      if (heights.empty()) return;
      std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
      top_height = bottom = heights[heights.size() / 2];
    }
    const double lowest_seen = bottom;
    if (config.support_height) bottom = std::min(bottom, *config.support_height);

    // The hidden part's extent: the full mask's footprint where its rays cross the top height,
    // kept where the vertical column below, down to the least the object can stand, also
    // projects into the mask. A ray that grazes the object's side crosses the top height
    // beside it, over a neighbour's top; the column there projects out of the mask.
    const auto size = config.class_size.find(inst.class_id);
    std::array<double, 3> edges{};
    if (size != config.class_size.end()) {
      edges = {size->second.x(), size->second.y(), size->second.z()};
      std::sort(edges.begin(), edges.end());
    }
    double column_bottom = lowest_seen;
    if (size != config.class_size.end()) column_bottom = std::min(column_bottom, top_height - edges[0]);
    if (config.support_height) column_bottom = std::max(column_bottom, *config.support_height);
    std::vector<Eigen::Vector3f> footprint, columns;
    const int step = full_px > 5000 ? 2 : 1;
    forEachFullPixel([&](int u, int v, std::size_t) {
      Eigen::Vector3f x;
      if (u % step || v % step || !rayAtHeight(camera, u, v, top_height, x)) return;
      footprint.push_back(x);
      if (column_bottom >= top_height) return;  // no column: the footprint stays as it is
      const auto below = pixelOf(camera, Eigen::Vector3d(x.x(), x.y(), column_bottom));
      const bool in_image = below && below->x() >= 0 && below->y() >= 0 && below->x() < W && below->y() < inst.full.height;
      if (!in_image || inst.full.at(below->x(), below->y())) columns.push_back(x);
    });
    if (!columns.empty()) footprint.swap(columns);
    seg.full_box = principalFootprint(footprint, bottom, top_height);
    if (size != config.class_size.end())
      seg.full_box = boundedFootprint(seg.full_box, seg.points, edges[2] + config.size_slack, edges[1] + config.size_slack);
    if (seg.points.empty()) {
      seg.centroid = seg.full_box.center;
      seg.top = seg.full_box.center;
      seg.top.z() = top_height;
      seg.box = seg.full_box;
    }
  };
  // Segments are independent: both cores take turns, each writing only its own.
  const unsigned workers = std::min<unsigned>(std::max(1u, std::thread::hardware_concurrency()),
                                              static_cast<unsigned>(instances.size()));
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < instances.size(); i = next++) build(i);
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return segments;
}

}  // namespace pilepick
