#include "pilepick/core/mesh_sampling.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pilepick {

namespace {

using Eigen::Vector3d;

Vector3d vertex(const TriangleMesh& m, std::uint32_t k) { return m.vertices[k].cast<double>(); }

// Rows parallel to the longest edge, `spacing` apart, each row sampled `spacing` apart:
// the point count follows the area (plus the perimeter), even for long thin triangles.
// With `clip`, only the points inside it are made: a bin floor of two huge triangles then
// costs what the few square centimetres near a gripper need, and the points are exactly
// those of the unclipped sampling.
void sampleTriangle(const Vector3d& a, const Vector3d& b, const Vector3d& c, double spacing,
                    std::vector<Vector3d>& out, const Eigen::AlignedBox3d* clip = nullptr) {
  const Vector3d* p[3] = {&a, &b, &c};
  const double len[3] = {(b - a).norm(), (c - b).norm(), (a - c).norm()};
  const int e = static_cast<int>(std::max_element(len, len + 3) - len);
  const Vector3d& s = *p[e];
  const Vector3d& t = *p[(e + 1) % 3];
  const Vector3d& r = *p[(e + 2) % 3];
  const double base = len[e];
  const double height = base > 0 ? (t - s).cross(r - s).norm() / base : 0;
  const int rows = std::max(1, static_cast<int>(std::ceil(height / spacing)));
  for (int k = 0; k <= rows; ++k) {
    const double f = static_cast<double>(k) / rows;
    const Vector3d from = s + f * (r - s);
    const Vector3d to = t + f * (r - t);
    const int n = static_cast<int>(std::ceil((1 - f) * base / spacing));
    // The row's parameter range [lo, hi] inside the clip box (slab clipping).
    double lo = 0, hi = 1;
    if (clip) {
      for (int d = 0; d < 3 && lo <= hi; ++d) {
        const double dir = to[d] - from[d];
        if (std::abs(dir) < 1e-15) {
          if (from[d] < clip->min()[d] || from[d] > clip->max()[d]) hi = -1;
          continue;
        }
        double t0 = (clip->min()[d] - from[d]) / dir, t1 = (clip->max()[d] - from[d]) / dir;
        if (t0 > t1) std::swap(t0, t1);
        lo = std::max(lo, t0);
        hi = std::min(hi, t1);
      }
      if (lo > hi) continue;
    }
    if (n == 0) {
      out.push_back(from);
      continue;
    }
    const int q0 = std::max(0, static_cast<int>(std::floor(lo * n)));
    const int q1 = std::min(n, static_cast<int>(std::ceil(hi * n)));
    for (int q = q0; q <= q1; ++q) out.push_back(from + (static_cast<double>(q) / n) * (to - from));
  }
}

}  // namespace

std::vector<Vector3d> sampleSurface(const TriangleMesh& mesh, double spacing, std::vector<Vector3d>* normals) {
  if (!(spacing > 0)) throw std::invalid_argument("sampleSurface: spacing must be positive");
  std::vector<Vector3d> out;
  out.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) out.push_back(v.cast<double>());
  // A vertex's normal: its triangles' normals weighted by their areas.
  std::vector<Vector3d> vertex_normals;
  if (normals) {
    vertex_normals.assign(mesh.vertices.size(), Vector3d::Zero());
    for (const auto& tri : mesh.triangles) {
      const Vector3d n = (vertex(mesh, tri[1]) - vertex(mesh, tri[0])).cross(vertex(mesh, tri[2]) - vertex(mesh, tri[0]));
      for (int k = 0; k < 3; ++k) vertex_normals[tri[k]] += n;
    }
    normals->clear();
    for (const auto& n : vertex_normals) normals->push_back(n.normalized());
  }
  for (const auto& tri : mesh.triangles) {
    const std::size_t before = out.size();
    sampleTriangle(vertex(mesh, tri[0]), vertex(mesh, tri[1]), vertex(mesh, tri[2]), spacing, out);
    if (!normals) continue;
    const Vector3d n =
        (vertex(mesh, tri[1]) - vertex(mesh, tri[0])).cross(vertex(mesh, tri[2]) - vertex(mesh, tri[0])).normalized();
    normals->insert(normals->end(), out.size() - before, n);
  }
  return out;
}

void sampleSurfaceNear(const TriangleMesh& mesh, double spacing, const Eigen::AlignedBox3d& clip, std::vector<Vector3d>& out) {
  for (const auto& tri : mesh.triangles) {
    const Vector3d a = vertex(mesh, tri[0]), b = vertex(mesh, tri[1]), c = vertex(mesh, tri[2]);
    Eigen::AlignedBox3d tb(a);
    tb.extend(b);
    tb.extend(c);
    if (tb.intersects(clip)) sampleTriangle(a, b, c, spacing, out, &clip);
  }
}

}  // namespace pilepick
