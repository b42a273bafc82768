#include "pilepick/decision/shape_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "pilepick/core/mask.h"
#include "pilepick/core/mesh_sampling.h"
#include "pilepick/core/mesh_stacking.h"
#include "pilepick/core/parallel.h"

namespace pilepick {

using Eigen::Vector3d;

// A class mesh's surface samples and, over its bounds grown by `reach`, the nearest sample
// to each grid cell's centre: a closest-point lookup in constant time.
struct ShapeFitter::Model {
  std::vector<Vector3d> samples, normals;
  std::vector<Vector3d> checks;  // the samples tested against the view, evenly picked
  Vector3d lo = Vector3d::Zero();
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  double cell = 0;
  std::vector<int> nearest;  // per cell, a sample index or -1 (none within reach)
  Vector3d half_extent = Vector3d::Zero();  // half the sizes of the samples' bounds

  Model(const TriangleMesh& mesh, const ShapeFitParams& p) : cell(p.cell) {
    samples = sampleSurface(mesh, p.spacing, &normals);
    const std::size_t stride = std::max<std::size_t>(1, samples.size() / static_cast<std::size_t>(p.max_checks));
    for (std::size_t k = 0; k < samples.size(); k += stride) checks.push_back(samples[k]);
    Eigen::AlignedBox3d box;
    for (const auto& s : samples) box.extend(s);
    if (box.isEmpty()) return;
    half_extent = 0.5 * box.sizes();
    lo = box.min() - Vector3d::Constant(p.reach);
    const Vector3d extent = box.max() + Vector3d::Constant(p.reach) - lo;
    for (int d = 0; d < 3; ++d) dims[d] = std::max(1, static_cast<int>(std::ceil(extent[d] / cell)));
    nearest.assign(static_cast<std::size_t>(dims.prod()), -1);
    std::vector<float> best(nearest.size(), std::numeric_limits<float>::infinity());
    // Cell centres per axis, and each sample's squared offsets to them axis by axis: the
    // window of cells around a sample costs one add per cell.
    std::array<std::vector<double>, 3> centres;
    for (int d = 0; d < 3; ++d)
      for (int i = 0; i < dims[d]; ++i) centres[d].push_back(lo[d] + cell * (i + 0.5));
    const int r = static_cast<int>(std::ceil(p.reach / cell));
    std::array<std::vector<double>, 3> offset2;
    for (int k = 0; k < static_cast<int>(samples.size()); ++k) {
      const Eigen::Vector3i c = cellOf(samples[k]);
      Eigen::Vector3i from, to;
      for (int d = 0; d < 3; ++d) {
        from[d] = std::max(0, c[d] - r);
        to[d] = std::min(dims[d] - 1, c[d] + r);
        offset2[d].clear();
        for (int i = from[d]; i <= to[d]; ++i) {
          const double o = centres[d][i] - samples[k][d];
          offset2[d].push_back(o * o);
        }
      }
      for (int z = from.z(); z <= to.z(); ++z)
        for (int y = from.y(); y <= to.y(); ++y) {
          const double yz = offset2[1][y - from.y()];
          const double zz = offset2[2][z - from.z()];
          const std::size_t row = index(0, y, z);
          for (int x = from.x(); x <= to.x(); ++x) {
            const float d2 = static_cast<float>(offset2[0][x - from.x()] + yz + zz);
            if (d2 < best[row + x]) {
              best[row + x] = d2;
              nearest[row + x] = k;
            }
          }
        }
    }
  }

  Eigen::Vector3i cellOf(const Vector3d& q) const {
    const Vector3d c = (q - lo) / cell;
    return {static_cast<int>(std::floor(c.x())), static_cast<int>(std::floor(c.y())), static_cast<int>(std::floor(c.z()))};
  }
  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * dims.y() + y) * dims.x() + x;
  }
  // The sample nearest `q` (object frame), or -1 when `q` lies off the grid or far from all.
  int closest(const Vector3d& q) const {
    const Eigen::Vector3i c = cellOf(q);
    if ((c.array() < 0).any() || (c.array() >= dims.array()).any()) return -1;
    return nearest[index(c.x(), c.y(), c.z())];
  }
};

// A class's model, made the first time a segment of the class is fitted: most frames hold
// a few of the classes, and piles are fitted in parallel.
struct ShapeFitter::Lazy {
  TriangleMesh mesh;
  std::once_flag once;
  std::unique_ptr<const Model> model;

  explicit Lazy(const TriangleMesh& m) : mesh(m) {}
  const Model& get(const ShapeFitParams& p) {
    std::call_once(once, [&] { model = std::make_unique<const Model>(mesh, p); });
    return *model;
  }
};

namespace {

constexpr double kSlide = 0.1;  // weight of point-to-point against point-to-plane rows

// Gauss-Newton on point-to-plane residuals: each row asks that a model point move along
// `dir` by -r. The motion turns about `centre` (small angles) and shifts; damped so a
// direction no row constrains (a cylinder's own axis) stays put.
struct PlaneRows {
  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  Vector3d centre = Vector3d::Zero();
  int rows = 0;

  void add(const Vector3d& m, const Vector3d& dir, double r, double w) {
    Eigen::Matrix<double, 6, 1> j;
    j << (m - centre).cross(dir), dir;
    // The lower triangle only: LDLT reads no more.
    for (int c = 0; c < 6; ++c)
      for (int k = c; k < 6; ++k) a(k, c) += j(c) * (w * j(k));
    b -= w * r * j;
    ++rows;
  }
  // add(m, Vector3d::Unit(axis), r, w), whose row has three nonzeros.
  void addAxis(const Vector3d& m, int axis, double r, double w) {
    const Vector3d p = m - centre;
    const int i = (axis + 1) % 3, k = (axis + 2) % 3;  // p × e_axis = p_k e_i - p_i e_k
    const int lo = std::min(i, k), hi = std::max(i, k);
    double jj[3] = {0, 0, 0};
    jj[i] = p[k];
    jj[k] = -p[i];
    const int at[3] = {lo, hi, 3 + axis};
    const double v[3] = {jj[lo], jj[hi], 1.0};
    for (int c = 0; c < 3; ++c)
      for (int n = c; n < 3; ++n) a(at[n], at[c]) += v[c] * (w * v[n]);
    for (int n = 0; n < 3; ++n) b(at[n]) -= w * r * v[n];
    ++rows;
  }
  Eigen::Isometry3d motion() const {
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    if (rows < 6) return out;
    const double damping = 1e-6 * a.trace() + 1e-12;
    const Eigen::Matrix<double, 6, 1> x = (a + damping * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(b);
    if (!x.allFinite()) return out;
    Vector3d w = x.head<3>(), v = x.tail<3>();
    // Steps are capped so one bad set of matches cannot throw the shape away.
    if (w.norm() > 0.3) w *= 0.3 / w.norm();
    if (v.norm() > 0.02) v *= 0.02 / v.norm();
    const double angle = w.norm();
    const Eigen::Matrix3d r = angle > 0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
    out.linear() = r;
    out.translation() = centre + v - r * centre;
    return out;
  }
};

// For each pixel of a window around a mask, the nearest pixel inside the mask (two raster
// passes propagating the nearest seed, as in 8SSEDT); -1 off the window or without a mask.
class NearestInside {
public:
  NearestInside(const Mask& mask, int margin) : width_(mask.width) {
    const PixelBox b = boundingBox(mask);
    if (b.width <= 0) return;
    x0_ = std::max(0, b.x - margin);
    y0_ = std::max(0, b.y - margin);
    w_ = std::min(mask.width, b.x + b.width + margin) - x0_;
    h_ = std::min(mask.height, b.y + b.height + margin) - y0_;
    near_.assign(static_cast<std::size_t>(w_) * h_, -1);
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x)
        if (mask.at(x0_ + x, y0_ + y)) near_[y * w_ + x] = (y0_ + y) * width_ + x0_ + x;
    auto relax = [&](int x, int y, int dx, int dy) {
      const int nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= w_ || ny >= h_) return;
      const int cand = near_[ny * w_ + nx];
      if (cand < 0) return;
      int& mine = near_[y * w_ + x];
      if (mine < 0 || dist2(x0_ + x, y0_ + y, cand) < dist2(x0_ + x, y0_ + y, mine)) mine = cand;
    };
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        relax(x, y, -1, 0);
        relax(x, y, 0, -1);
        relax(x, y, -1, -1);
        relax(x, y, 1, -1);
      }
    for (int y = h_ - 1; y >= 0; --y)
      for (int x = w_ - 1; x >= 0; --x) {
        relax(x, y, 1, 0);
        relax(x, y, 0, 1);
        relax(x, y, 1, 1);
        relax(x, y, -1, 1);
      }
  }
  /// The nearest inside pixel (u', v') to (u, v); false when unknown.
  bool at(int u, int v, int& nu, int& nv) const {
    const int x = u - x0_, y = v - y0_;
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return false;
    const int k = near_[y * w_ + x];
    if (k < 0) return false;
    nu = k % width_;
    nv = k / width_;
    return true;
  }

private:
  int dist2(int u, int v, int k) const {
    const int du = u - k % width_, dv = v - k / width_;
    return du * du + dv * dv;
  }
  int width_ = 0, x0_ = 0, y0_ = 0, w_ = 0, h_ = 0;
  std::vector<int> near_;  // image index of the nearest inside pixel
};

// What one pose makes of the view, for the model's check samples, and how many seen points
// it explains (within ShapeFitParams::inlier_distance) and how well.
struct ViewCheck {
  double in_front = 0, outside_mask = 0, below_floor = 0;
  double inlier_share = 0, inlier_rms = 0;
};

}  // namespace

ShapeFitter::ShapeFitter(const std::map<int, TriangleMesh>& class_meshes, const ShapeFitParams& params)
    : params_(params) {
  const ShapeFitParams& p = params_;
  if (!(p.spacing > 0) || !(p.cell > 0) || !(p.reach > 0) || p.yaw_steps < 1 || p.coarse_iterations < 0 ||
      p.fine_iterations < 0 || p.kept < 1 || !(p.free_margin >= 0) || !(p.push_reach >= 0) || !(p.mask_weight >= 0) ||
      p.mask_reach_px < 0 || p.min_points < 3 || p.max_points < 3 || p.max_checks < 1 || !(p.inlier_distance > 0))
    throw std::invalid_argument("shape fit: a parameter is negative, zero where it must not be, or not a number");
  for (const auto& [id, mesh] : class_meshes)
    if (!mesh.triangles.empty()) models_.emplace(id, std::make_unique<Lazy>(mesh));
}

ShapeFitter::~ShapeFitter() = default;
ShapeFitter::ShapeFitter(ShapeFitter&&) noexcept = default;
ShapeFitter& ShapeFitter::operator=(ShapeFitter&&) noexcept = default;

ShapeFit ShapeFitter::fit(const Segment& segment, const CameraView& view, const BinGeometry* bin) const {
  ShapeFit out;
  const auto found = models_.find(segment.class_id);
  if (found == models_.end() || static_cast<int>(segment.points.size()) < params_.min_points) return out;
  const Model& model = found->second->get(params_);
  const ShapeFitParams& p = params_;

  std::vector<Vector3d> finite;
  for (const auto& q : segment.points)
    if (q.allFinite()) finite.push_back(q.cast<double>());
  if (static_cast<int>(finite.size()) < p.min_points) return out;
  std::vector<Vector3d> seen;  // evenly picked
  const std::size_t stride = std::max<std::size_t>(1, finite.size() / static_cast<std::size_t>(p.max_points));
  for (std::size_t k = 0; k < finite.size(); k += stride) seen.push_back(finite[k]);
  Vector3d centroid = Vector3d::Zero();
  for (const auto& s : seen) centroid += s;
  centroid /= static_cast<double>(seen.size());

  const CameraModel* camera = view.camera;
  const Image<float>* depth = view.depth;
  const bool has_depth = camera && depth && depth->width == camera->width && depth->height == camera->height;
  const bool has_mask = camera && segment.full.width == camera->width && segment.full.height == camera->height;
  const Eigen::Isometry3d camera_T_world = camera ? camera->pose.inverse() : Eigen::Isometry3d::Identity();
  const Vector3d eye = camera ? camera->pose.translation() : Vector3d(centroid + Vector3d::UnitZ());
  const Vector3d ray = (centroid - eye).normalized();

  // A world point's pixel and Z-depth; false off the image or behind the camera.
  auto project = [&](const Vector3d& w, int& u, int& v, double& z) {
    const Vector3d c = camera_T_world * w;
    z = c.z();
    if (!(z > 1e-6)) return false;
    u = static_cast<int>(std::lround(camera->fx * c.x() / z + camera->cx));
    v = static_cast<int>(std::lround(camera->fy * c.y() / z + camera->cy));
    return u >= 0 && v >= 0 && u < camera->width && v < camera->height;
  };
  auto seenDepth = [&](int u, int v) {
    const float d = depth->at(u, v);
    return std::isfinite(d) && d > 0 ? static_cast<double>(d) : 0.0;
  };
  auto floorHeight = [&](const Vector3d& w) { return bin ? bin->toBin(w).z() : 0.0; };
  const NearestInside inside(has_mask ? segment.full : Mask(), p.mask_reach_px);

  // One step from `pose` (when `move`), and the misfit of `pose` before it.
  auto step = [&](Eigen::Isometry3d& pose, double reach, bool move, ViewCheck& check, double& rms) {
    PlaneRows rows;
    rows.centre = centroid;
    const Eigen::Isometry3d inv = pose.inverse();
    double sum = 0, inlier_sum = 0;
    std::size_t inliers = 0;
    for (const auto& s : seen) {
      const int k = model.closest(inv * s);
      double d = p.reach;
      if (k >= 0) {
        const Vector3d m = pose * model.samples[k];
        const Vector3d n = pose.linear() * model.normals[k];
        const double along = (m - s).dot(n);
        // Off the sample's plane counts in full; beside the sample only past the half gap
        // to the next sample, where the seen point has left the surface.
        const double beside = std::max(0.0, std::sqrt(std::max(0.0, (m - s).squaredNorm() - along * along)) - 0.5 * p.spacing);
        d = std::min(p.reach, std::sqrt(along * along + beside * beside));
        if ((m - s).norm() < reach) {
          rows.add(m, n, along, 1.0);
          // A little point-to-point keeps the shape from sliding along its own faces.
          for (int a = 0; a < 3; ++a) rows.addAxis(m, a, (m - s)[a], kSlide);
        }
      }
      sum += d * d;
      if (d <= p.inlier_distance) {
        ++inliers;
        inlier_sum += d * d;
      }
    }
    rms = std::sqrt(sum / static_cast<double>(seen.size()));
    check = {};
    check.inlier_share = static_cast<double>(inliers) / static_cast<double>(seen.size());
    check.inlier_rms = inliers ? std::sqrt(inlier_sum / static_cast<double>(inliers)) : 0.0;
    // The view's constraints weigh as much, together, as the seen points at most.
    const double weight = static_cast<double>(seen.size()) / static_cast<double>(model.checks.size());
    const Vector3d up = bin ? Vector3d(bin->pose.linear() * Vector3d::UnitZ()) : Vector3d::UnitZ();
    for (const auto& local : model.checks) {
      const Vector3d m = pose * local;
      if (bin) {
        const double h = floorHeight(m);
        if (h < -p.free_margin) {
          check.below_floor += 1;
          rows.add(m, up, h, weight);
        }
      }
      int u = 0, v = 0;
      double z = 0;
      if (!camera || !project(m, u, v, z)) continue;
      // A shape's outline falls between pixels: only what its neighbours agree on counts.
      auto everyNeighbour = [&](auto&& disagrees) {
        const int du[5] = {0, 1, -1, 0, 0}, dv[5] = {0, 0, 0, 1, -1};
        for (int k = 0; k < 5; ++k) {
          const int x = std::clamp(u + du[k], 0, camera->width - 1), y = std::clamp(v + dv[k], 0, camera->height - 1);
          if (!disagrees(x, y)) return false;
        }
        return true;
      };
      if (has_mask && everyNeighbour([&](int x, int y) { return !segment.full.at(x, y); })) {
        check.outside_mask += 1;
        // Outside the full mask: towards the ray of the nearest pixel inside, at the same depth.
        int iu = 0, iv = 0;
        if (p.mask_weight > 0 && inside.at(u, v, iu, iv)) {
          const Vector3d q = camera->pose * Vector3d((iu - camera->cx) / camera->fx * z, (iv - camera->cy) / camera->fy * z, z);
          const double gap = (q - m).norm();
          if (gap > 0) rows.add(m, (q - m) / gap, -gap, p.mask_weight * weight);
        }
      }
      if (!has_depth) continue;
      const double d = seenDepth(u, v);
      if (d > 0 && z < d - p.free_margin) {
        if (everyNeighbour([&](int x, int y) { return z < seenDepth(x, y) - p.free_margin; })) check.in_front += 1;
        // Just in front of what the camera saw: back along the ray. Far in front, the shape
        // sticks out of its silhouette, which a push along the ray would not mend.
        if (d - z < p.push_reach) rows.add(m, (m - eye).normalized(), (m - eye).norm() * (z - d) / z, weight);
      }
    }
    const double n = static_cast<double>(model.checks.size());
    check.in_front /= n;
    check.outside_mask /= n;
    check.below_floor /= n;
    if (move) pose = rows.motion() * pose;
  };
  auto misfit = [&](double rms, const ViewCheck& c) {
    return rms / 0.004 + 3 * c.in_front + 1 * c.outside_mask + 3 * c.below_floor;
  };

  // Starts: each of the mesh's six axes up, turned about the vertical, centred behind the seen
  // points by half the shape's depth along the viewing ray.
  const Vector3d axes[6] = {Vector3d::UnitX(), -Vector3d::UnitX(), Vector3d::UnitY(),
                            -Vector3d::UnitY(), Vector3d::UnitZ(), -Vector3d::UnitZ()};
  const Vector3d& half = model.half_extent;
  struct Start {
    Eigen::Isometry3d pose;
    double score;
    double rms;
    ViewCheck check;
  };
  std::vector<Start> starts;
  constexpr double kPi = 3.14159265358979323846;
  // The seen points' main horizontal direction: a box's long side or a lying can's axis
  // mostly runs along it, so headings start from there.
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
  for (const auto& q : seen) spread += (q - centroid).head<2>() * (q - centroid).head<2>().transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> pca(spread);
  const Eigen::Vector2d main_axis = pca.eigenvectors().col(1);
  const double heading = std::atan2(main_axis.y(), main_axis.x());
  for (const Vector3d& up : axes)
    for (int y = 0; y < p.yaw_steps; ++y) {
      const double yaw = heading + 2 * kPi * y / p.yaw_steps;
      const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix() *
                                Eigen::Quaterniond::FromTwoVectors(up, Vector3d::UnitZ()).toRotationMatrix();
      const Vector3d local_ray = r.transpose() * ray;
      const double depth_along = local_ray.cwiseAbs().dot(half);
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = r;
      pose.translation() = centroid + ray * depth_along * 0.5;
      starts.push_back({pose, 0, 0, {}});
    }
  auto run = [&](Start& s, int iterations, int done, int total) {
    for (int it = 0; it < iterations; ++it) {
      // Matches are taken from ever closer: far ones pull a rough start in, near ones refine.
      const double reach = p.reach * (1.0 - 0.6 * static_cast<double>(done + it) / std::max(1, total));
      step(s.pose, reach, true, s.check, s.rms);
    }
    step(s.pose, p.reach, false, s.check, s.rms);
    s.score = misfit(s.rms, s.check);
  };
  const int total = p.coarse_iterations + p.fine_iterations;
  for (Start& s : starts) run(s, p.coarse_iterations, 0, total);
  // A stable order for equal scores keeps the choice the same whatever the platform's sort.
  std::vector<int> order(starts.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return starts[a].score < starts[b].score; });
  order.resize(std::min<std::size_t>(order.size(), static_cast<std::size_t>(p.kept)));
  for (const int k : order) run(starts[k], p.fine_iterations, p.coarse_iterations, total);
  const int best = *std::min_element(order.begin(), order.end(), [&](int a, int b) {
    return starts[a].score < starts[b].score || (starts[a].score == starts[b].score && a < b);
  });
  const Start& s = starts[best];
  if (!s.pose.matrix().allFinite()) return out;
  out.fitted = true;
  out.pose = s.pose;
  out.residual = s.rms;
  out.in_front = s.check.in_front;
  out.outside_mask = s.check.outside_mask;
  out.below_floor = s.check.below_floor;
  out.inlier_share = s.check.inlier_share;
  out.inlier_residual = s.check.inlier_rms;
  return out;
}

ShapeFits ShapeFitter::fitAll(const Segments& segments, const CameraView& view, const BinGeometry* bin, int threads) const {
  ShapeFits out;
  out.fits.resize(segments.size());
  out.heights.resize(segments.size());
  std::vector<TriangleMesh> meshes(segments.size());
  forEachIndex(segments.size(), threads, [&](std::size_t i) {
    ShapeFit f = fit(segments[i], view, bin);
    if (f.fitted) f.mesh = transformed(models_.at(segments[i].class_id)->mesh, f.pose);
    meshes[i] = f.mesh;
    out.heights[i] = shapeHeights(f.mesh);
    out.fits[i] = std::move(f);
  });
  auto stacked = directBlockersAt(meshes, {0.002, 0.01});
  out.blockers = std::move(stacked[0]);
  out.clear_blockers = std::move(stacked[1]);
  return out;
}

}  // namespace pilepick
