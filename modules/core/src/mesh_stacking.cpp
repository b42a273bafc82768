#include "pilepick/core/mesh_stacking.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "pilepick/core/mesh_sampling.h"

namespace pilepick {

namespace {

using Eigen::Vector3d;

Vector3d vertex(const TriangleMesh& m, std::uint32_t k) { return m.vertices[k].cast<double>(); }

Eigen::AlignedBox3d toDouble(const Eigen::AlignedBox3f& b) {
  return b.isEmpty() ? Eigen::AlignedBox3d() : Eigen::AlignedBox3d(b.min().cast<double>(), b.max().cast<double>());
}

// Vertical rays cast down (-z) against one mesh, with a uniform 2D grid over its xy
// bounds so a ray tests only the triangles whose xy bounds cover its cell.
class DownCaster {
public:
  explicit DownCaster(const TriangleMesh& mesh) : mesh_(mesh) {
    const Eigen::AlignedBox3f b = bounds(mesh);
    if (b.isEmpty() || mesh.triangles.empty()) return;
    lo_ = b.min().head<2>().cast<double>();
    const Eigen::Vector2d extent = (b.max().head<2>().cast<double>() - lo_).cwiseMax(1e-6);
    // About one triangle per cell, capped so a large flat mesh cannot blow the memory.
    const double cell = std::max(std::sqrt(extent.prod() / static_cast<double>(mesh.triangles.size())), 1e-4);
    nx_ = std::clamp(static_cast<int>(std::ceil(extent.x() / cell)), 1, 256);
    ny_ = std::clamp(static_cast<int>(std::ceil(extent.y() / cell)), 1, 256);
    inv_cell_ = {nx_ / extent.x(), ny_ / extent.y()};
    // Two passes (count, then fill) into one flat array: compact and cache-friendly.
    std::vector<std::array<int, 4>> spans(mesh.triangles.size());
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      Eigen::AlignedBox2d tb;
      for (int k = 0; k < 3; ++k) tb.extend(vertex(mesh, mesh.triangles[t][k]).head<2>());
      const auto [x0, y0] = cellOf(tb.min());
      const auto [x1, y1] = cellOf(tb.max());
      spans[t] = {x0, y0, x1, y1};
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) ++start_[static_cast<std::size_t>(y) * nx_ + x + 1];
    }
    for (std::size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
    items_.resize(start_.back());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (std::size_t t = 0; t < spans.size(); ++t) {
      const auto [x0, y0, x1, y1] = spans[t];
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) items_[fill[static_cast<std::size_t>(y) * nx_ + x]++] = static_cast<int>(t);
    }
  }

  /// Nearest surface below `p` (distance > 0): its distance and whether it faces up.
  /// A down-facing nearest hit means `p` is inside the mesh.
  bool nearestBelow(const Vector3d& p, double& distance, bool& faces_up) const {
    distance = std::numeric_limits<double>::infinity();
    forEachHit(p, [&](double t, double nz) {
      if (t < distance) {
        distance = t;
        faces_up = nz > 0;
      }
      return true;
    });
    return std::isfinite(distance);
  }

  /// True when any of the mesh lies below `p` at its (x, y).
  bool anyBelow(const Vector3d& p) const {
    bool hit = false;
    forEachHit(p, [&](double, double) {
      hit = true;
      return false;
    });
    return hit;
  }

private:
  std::pair<int, int> cellOf(const Eigen::Vector2d& q) const {
    const Eigen::Vector2d c = (q - lo_).cwiseProduct(inv_cell_);
    return {std::clamp(static_cast<int>(std::floor(c.x())), 0, nx_ - 1),
            std::clamp(static_cast<int>(std::floor(c.y())), 0, ny_ - 1)};
  }

  // Möller–Trumbore for the direction (0, 0, -1). Calls f(distance, normal z) for every
  // hit below p; f returns false to stop. Barycentric bounds are slightly inclusive so a
  // ray through the shared edge of two triangles is never lost between them.
  template <class F>
  void forEachHit(const Vector3d& p, F f) const {
    if (nx_ == 0) return;
    const Eigen::Vector2d c = (p.head<2>() - lo_).cwiseProduct(inv_cell_);
    if (c.x() < -1e-9 || c.y() < -1e-9 || c.x() > nx_ + 1e-9 || c.y() > ny_ + 1e-9) return;
    const auto [x, y] = cellOf(p.head<2>());
    const std::size_t cell = static_cast<std::size_t>(y) * nx_ + x;
    constexpr double kEdge = 1e-9;
    const Vector3d dir(0, 0, -1);
    for (int k = start_[cell]; k < start_[cell + 1]; ++k) {
      const auto& tri = mesh_.triangles[items_[k]];
      const Vector3d v0 = vertex(mesh_, tri[0]);
      const Vector3d e1 = vertex(mesh_, tri[1]) - v0;
      const Vector3d e2 = vertex(mesh_, tri[2]) - v0;
      const Vector3d pvec = dir.cross(e2);
      const double det = e1.dot(pvec);
      if (std::abs(det) < 1e-18) continue;  // vertical triangle: the ray runs along it
      const double inv = 1.0 / det;
      const Vector3d tvec = p - v0;
      const double u = tvec.dot(pvec) * inv;
      if (u < -kEdge || u > 1 + kEdge) continue;
      const Vector3d qvec = tvec.cross(e1);
      const double v = dir.dot(qvec) * inv;
      if (v < -kEdge || u + v > 1 + kEdge) continue;
      const double t = e2.dot(qvec) * inv;
      if (t <= 0) continue;
      if (!f(t, e1.cross(e2).z())) return;
    }
  }

  const TriangleMesh& mesh_;
  Eigen::Vector2d lo_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d inv_cell_ = Eigen::Vector2d::Zero();
  int nx_ = 0, ny_ = 0;
  std::vector<int> start_;  // cell k's triangles are items_[start_[k] .. start_[k + 1])
  std::vector<int> items_;
};
// Is some sample of j above i by more than `tol`, at least `tol` inside i's footprint?
bool isAbove(const std::vector<Vector3d>& samples_j, const Eigen::AlignedBox3d& box_i, const DownCaster& caster_i,
             double tol) {
  // Eight directions: the footprint is eroded by at least 0.92 tol whatever the wall's
  // heading (four would leave only 0.71 tol against diagonal walls).
  const double h = tol * std::sqrt(0.5);
  const Vector3d offsets[8] = {{tol, 0, 0}, {-tol, 0, 0}, {0, tol, 0}, {0, -tol, 0},
                               {h, h, 0},   {h, -h, 0},   {-h, h, 0}, {-h, -h, 0}};
  for (const Vector3d& p : samples_j) {
    if (p.z() <= box_i.min().z() + tol || p.x() < box_i.min().x() + tol || p.x() > box_i.max().x() - tol ||
        p.y() < box_i.min().y() + tol || p.y() > box_i.max().y() - tol)
      continue;
    double gap = 0;
    bool faces_up = false;
    // A down-facing nearest hit: p is inside i (interpenetration), which says nothing
    // about j being on top.
    if (!caster_i.nearestBelow(p, gap, faces_up) || !faces_up || gap <= tol) continue;
    // i must also lie under p a tolerance to every side, so a taller neighbour touching
    // i's side (its wall exactly over i's top edge) does not count.
    bool inside = true;
    for (const Vector3d& o : offsets)
      if (!caster_i.anyBelow(p + o)) {
        inside = false;
        break;
      }
    if (inside) return true;
  }
  return false;
}
}  // namespace

std::vector<std::vector<std::vector<int>>> directBlockersAt(const std::vector<TriangleMesh>& objects,
                                                           const std::vector<double>& tolerances, double spacing) {
  const int n = static_cast<int>(objects.size());
  std::vector<std::vector<Vector3d>> samples(n);
  std::vector<Eigen::AlignedBox3d> boxes(n);
  std::vector<DownCaster> casters;
  casters.reserve(n);
  for (int k = 0; k < n; ++k) {
    samples[k] = sampleSurface(objects[k], spacing);
    boxes[k] = toDouble(bounds(objects[k]));
    casters.emplace_back(objects[k]);
  }
  std::vector<std::vector<std::vector<int>>> out;
  for (const double tolerance : tolerances) {
    std::vector<std::vector<int>>& direct = out.emplace_back(n);
    for (int i = 0; i < n; ++i) {
      if (boxes[i].isEmpty()) continue;
      for (int j = 0; j < n; ++j) {
        if (j == i || boxes[j].isEmpty()) continue;
        // Cheap rejection: j must overlap i's eroded footprint and reach above i's bottom.
        const Eigen::AlignedBox3d& bi = boxes[i];
        const Eigen::AlignedBox3d& bj = boxes[j];
        if (bj.max().z() <= bi.min().z() + tolerance || bj.max().x() < bi.min().x() + tolerance ||
            bj.min().x() > bi.max().x() - tolerance || bj.max().y() < bi.min().y() + tolerance ||
            bj.min().y() > bi.max().y() - tolerance)
          continue;
        if (isAbove(samples[j], bi, casters[i], tolerance)) direct[i].push_back(j);
      }
    }
  }
  return out;
}

std::vector<std::vector<int>> directBlockers(const std::vector<TriangleMesh>& objects, double tolerance,
                                             double spacing) {
  return directBlockersAt(objects, {tolerance}, spacing).front();
}

}  // namespace pilepick
