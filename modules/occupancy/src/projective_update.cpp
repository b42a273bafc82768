// The projective update: instead of tracing a ray per pixel through the voxels (OctoMap's
// insertPointCloud), visit each voxel once and look at the pixels it projects to.
//  1. Voxels that hold a measured point are occupied, OctoMap's end-point rule.
//  2. A voxel whose centre is nearer than the depth of the pixel it projects to is free.
//  3. Otherwise it is free if the ray of some pixel of its footprint passes through it
//     before reaching its surface (a voxel half hidden by an edge, as OctoMap finds it
//     when one of its rays crosses the voxel); a max-depth pyramid of the image rejects
//     the many voxels no pixel can see into with four reads. The rest is unknown.
#include <algorithm>
#include <limits>
#include <thread>
#include <vector>

#include "voxel_grid.h"

namespace pilepick::occupancy_detail {
namespace {

constexpr std::uint32_t kNoVoxel = std::numeric_limits<std::uint32_t>::max();
constexpr float kNoReturn = -std::numeric_limits<float>::infinity();

// Runs body(begin, end) over [0, count) in contiguous chunks, one per thread; each item is
// written by exactly one thread, so the result does not depend on the thread count.
template <class Body>
void parallelFor(std::size_t count, int threads, const Body& body) {
  std::size_t t = threads > 0 ? static_cast<std::size_t>(threads) : std::max(1u, std::thread::hardware_concurrency());
  t = std::min(t, std::max<std::size_t>(1, count / 16));  // tiny jobs are not worth a thread
  std::vector<std::thread> workers;
  for (std::size_t i = 1; i < t; ++i) workers.emplace_back([&, i] { body(count * i / t, count * (i + 1) / t); });
  body(0, count / t);
  for (auto& w : workers) w.join();
}

// Level k holds the largest return in each 2^k x 2^k tile of the depth image.
class DepthMaxPyramid {
public:
  explicit DepthMaxPyramid(const Image<float>& depth) {
    Level base{depth.width, depth.height, std::vector<float>(depth.pixels())};
    for (std::size_t i = 0; i < depth.pixels(); ++i) base.max[i] = isReturn(depth.data[i]) ? depth.data[i] : kNoReturn;
    levels_.push_back(std::move(base));
    while (levels_.back().w > 1 || levels_.back().h > 1) {
      const Level& f = levels_.back();
      Level c{(f.w + 1) / 2, (f.h + 1) / 2, {}};
      c.max.resize(static_cast<std::size_t>(c.w) * c.h);
      for (int y = 0; y < c.h; ++y)
        for (int x = 0; x < c.w; ++x) {
          float m = kNoReturn;
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx)
              if (2 * x + dx < f.w && 2 * y + dy < f.h) m = std::max(m, f.at(2 * x + dx, 2 * y + dy));
          c.max[static_cast<std::size_t>(y) * c.w + x] = m;
        }
      levels_.push_back(std::move(c));
    }
  }

  // Largest return in the pixel rectangle [u0, u1] x [v0, v1] or a superset of it: at the
  // level whose tiles are at least as large as the rectangle it touches 2 x 2 tiles at most.
  float max(int u0, int v0, int u1, int v1) const {
    const int span = std::max(u1 - u0, v1 - v0) + 1;
    int k = 0;
    while ((1 << k) < span && k + 1 < static_cast<int>(levels_.size())) ++k;
    const Level& l = levels_[k];
    float m = kNoReturn;
    for (int y = v0 >> k; y <= (v1 >> k); ++y)
      for (int x = u0 >> k; x <= (u1 >> k); ++x) m = std::max(m, l.at(x, y));
    return m;
  }

private:
  struct Level {
    int w, h;
    std::vector<float> max;
    float at(int x, int y) const { return max[static_cast<std::size_t>(y) * w + x]; }
  };
  std::vector<Level> levels_;
};

// Step 1. The voxel of every point is found in parallel; the voxels are then marked in
// pixel order, so the label (of the point nearest the voxel centre, ties to the first
// pixel) does not depend on the threads.
void binPoints(const Image<float>& depth, const PixelRays& rays, const Image<std::uint16_t>& labels, int threads,
               VoxelGrid& g) {
  const double inverse = 1.0 / g.resolution;
  const std::size_t pixels = depth.pixels();
  std::vector<std::uint32_t> voxel(pixels, kNoVoxel);
  std::vector<float> dist2(pixels);
  parallelFor(static_cast<std::size_t>(depth.height), threads, [&](std::size_t begin, std::size_t end) {
    for (int v = static_cast<int>(begin); v < static_cast<int>(end); ++v)
      for (int u = 0; u < depth.width; ++u) {
        const std::size_t pixel = static_cast<std::size_t>(v) * depth.width + u;
        const float z = depth.data[pixel];
        if (!isReturn(z)) continue;
        float p[3];
        rays.point(u, v, z, p);
        int i[3];
        float e2 = 0;
        bool inside = true;
        for (int a = 0; a < 3 && inside; ++a) {
          i[a] = keyOf(p[a], inverse) - g.lo[a];
          inside = i[a] >= 0 && i[a] < g.n[a];
          const float e = inside ? p[a] - static_cast<float>(g.centre(a, i[a])) : 0.f;
          e2 += e * e;
        }
        if (!inside) continue;
        voxel[pixel] = static_cast<std::uint32_t>(g.index(i[0], i[1], i[2]));
        dist2[pixel] = e2;
      }
  });
  std::vector<float> best(g.size(), std::numeric_limits<float>::infinity());
  const std::uint16_t* l = labels.empty() ? nullptr : labels.data.data();
  for (std::size_t pixel = 0; pixel < pixels; ++pixel) {
    const std::uint32_t k = voxel[pixel];
    if (k == kNoVoxel) continue;
    g.state[k] = VoxelState::Occupied;
    if (dist2[pixel] < best[k]) {
      best[k] = dist2[pixel];
      g.label[k] = l ? l[pixel] : 0;
    }
  }
}

// Steps 2 and 3 for the voxels step 1 left.
class Classifier {
public:
  Classifier(const Image<float>& depth, const CameraModel& camera, const Image<std::uint16_t>& labels,
             const PixelRays& rays, const VoxelGrid& g)
      : depth_(depth), camera_(camera), labels_(labels.empty() ? nullptr : labels.data.data()), rays_(rays),
        pyramid_(depth), half_(0.5 * g.resolution) {
    const Eigen::Matrix3d r = camera.pose.inverse().linear();  // world axes in the camera frame
    // Half extents of the voxel's bounding box in the camera frame.
    reach_x_ = half_ * r.row(0).cwiseAbs().sum();
    reach_y_ = half_ * r.row(1).cwiseAbs().sum();
    near_ = half_ * r.row(2).cwiseAbs().sum();
  }

  // State and label of the voxel centred at `c` (world) = `p` (camera).
  void classify(const Eigen::Vector3d& c, const Eigen::Vector3d& p, VoxelState& state, std::uint16_t& label) const {
    state = VoxelState::Unknown;
    label = 0;
    if (p.z() <= 0) return;
    const double u = camera_.fx * p.x() / p.z() + camera_.cx + 0.5, v = camera_.fy * p.y() / p.z() + camera_.cy + 0.5;
    if (u >= 0 && v >= 0 && u < depth_.width && v < depth_.height) {
      const std::size_t pixel = static_cast<std::size_t>(static_cast<int>(v)) * depth_.width + static_cast<int>(u);
      const float z = depth_.data[pixel];
      if (isReturn(z)) {
        if (p.z() < z) {
          state = VoxelState::Free;
          return;
        }
        if (labels_) label = labels_[pixel];  // behind that pixel's surface: hidden by it
      }
    }
    if (seenThrough(c, p)) {
      state = VoxelState::Free;
      label = 0;
    }
  }

private:
  // True when the ray of a pixel whose centre falls in the voxel's projection enters the
  // voxel before it ends on its surface.
  bool seenThrough(const Eigen::Vector3d& c, const Eigen::Vector3d& p) const {
    const double z_near = p.z() - near_;  // camera z of the voxel's nearest corner
    if (z_near <= 0) return false;       // reaches behind the camera: leave it unknown
    // Pixel rectangle holding the voxel's projection: x / z and y / z over the camera-frame
    // box around the voxel (two reciprocals instead of projecting eight corners).
    const double z_far = p.z() + near_, inv_near = 1.0 / z_near, inv_far = 1.0 / z_far;
    const auto range = [&](double centre, double reach, double f, double principal, double& lo, double& hi) {
      const double a = centre - reach, b = centre + reach;
      lo = f * a * (a >= 0 ? inv_far : inv_near) + principal;
      hi = f * b * (b >= 0 ? inv_near : inv_far) + principal;
    };
    double u_lo, u_hi, v_lo, v_hi;
    range(p.x(), reach_x_, camera_.fx, camera_.cx, u_lo, u_hi);
    range(p.y(), reach_y_, camera_.fy, camera_.cy, v_lo, v_hi);
    // Clamped in floating point first: a voxel near the camera plane projects far outside.
    const auto pixel = [](double x, int size) {
      return static_cast<int>(std::clamp(x, -1.0, static_cast<double>(size)));
    };
    const int u0 = std::max(0, pixel(std::ceil(u_lo), depth_.width));
    const int v0 = std::max(0, pixel(std::ceil(v_lo), depth_.height));
    const int u1 = std::min(depth_.width - 1, pixel(std::floor(u_hi), depth_.width));
    const int v1 = std::min(depth_.height - 1, pixel(std::floor(v_hi), depth_.height));
    if (u0 > u1 || v0 > v1) return false;
    if (!(pyramid_.max(u0, v0, u1, v1) > z_near)) return false;  // every surface there is nearer

    const Eigen::Vector3d lo = c.array() - half_ - rays_.origin.array(), hi = c.array() + half_ - rays_.origin.array();
    for (int v = v0; v <= v1; ++v)
      for (int u = u0; u <= u1; ++u) {
        const float z = depth_.data[static_cast<std::size_t>(v) * depth_.width + u];
        if (!(z > z_near)) continue;  // also skips pixels without return
        // Slab test; the ray parameter is Z-depth, as the direction's camera z is 1.
        const Eigen::Vector3d d = rays_.direction(u, v);
        double enter = 0, leave = z;
        for (int a = 0; a < 3 && enter <= leave; ++a) {
          if (d[a] == 0) {
            if (lo[a] > 0 || hi[a] < 0) leave = -1;
            continue;
          }
          double t0 = lo[a] / d[a], t1 = hi[a] / d[a];
          if (t0 > t1) std::swap(t0, t1);
          enter = std::max(enter, t0);
          leave = std::min(leave, t1);
        }
        if (enter < leave) return true;
      }
    return false;
  }

  const Image<float>& depth_;
  const CameraModel& camera_;
  const std::uint16_t* labels_;
  const PixelRays& rays_;
  DepthMaxPyramid pyramid_;
  double half_;
  double reach_x_, reach_y_, near_;
};

void classify(const Image<float>& depth, const CameraModel& camera, const Image<std::uint16_t>& labels,
              const PixelRays& rays, int threads, VoxelGrid& g) {
  const Classifier classifier(depth, camera, labels, rays, g);
  // Camera coordinates of a voxel centre are sums of per-axis terms: R x + R y + (R z + t).
  const Eigen::Isometry3d camera_T_world = camera.pose.inverse();
  std::array<std::vector<Eigen::Vector3d>, 3> term;
  for (int a = 0; a < 3; ++a) {
    term[a].resize(g.n[a]);
    for (int i = 0; i < g.n[a]; ++i) term[a][i] = camera_T_world.linear().col(a) * g.centre(a, i);
  }
  for (auto& t : term[2]) t += camera_T_world.translation();

  const std::size_t rows = static_cast<std::size_t>(g.n[1]) * g.n[2];
  parallelFor(rows, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t row = begin; row < end; ++row) {
      const int iy = static_cast<int>(row % g.n[1]), iz = static_cast<int>(row / g.n[1]);
      const Eigen::Vector3d base = term[1][iy] + term[2][iz];
      const std::size_t first = g.index(0, iy, iz);
      for (int ix = 0; ix < g.n[0]; ++ix) {
        if (g.state[first + ix] == VoxelState::Occupied) continue;
        const Eigen::Vector3d c(g.centre(0, ix), g.centre(1, iy), g.centre(2, iz));
        classifier.classify(c, base + term[0][ix], g.state[first + ix], g.label[first + ix]);
      }
    }
  });
}

}  // namespace

VoxelGrid projectiveUpdate(const Image<float>& depth, const CameraModel& camera,
                           const Image<std::uint16_t>& labels, const Bounds3& bounds,
                           const OccupancyConfig& config) {
  checkImages(depth, camera, &labels);
  VoxelGrid g = VoxelGrid::over(bounds, config.resolution);
  const PixelRays rays(camera);
  binPoints(depth, rays, labels, config.threads, g);
  classify(depth, camera, labels, rays, config.threads, g);
  return g;
}

}  // namespace pilepick::occupancy_detail
