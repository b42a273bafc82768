#include "pilepick/evaluate/true_shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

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

// Samples only near `clip`: grasp checks look at a small volume of a large scene, so
// sampling everything would cost far more than the test itself.
void sampleNear(const TriangleMesh& mesh, double spacing, const Eigen::AlignedBox3d& clip, std::vector<Vector3d>& out) {
  for (const auto& tri : mesh.triangles) {
    const Vector3d a = vertex(mesh, tri[0]), b = vertex(mesh, tri[1]), c = vertex(mesh, tri[2]);
    Eigen::AlignedBox3d tb(a);
    tb.extend(b);
    tb.extend(c);
    if (tb.intersects(clip)) sampleTriangle(a, b, c, spacing, out, &clip);
  }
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

// Generalised winding number (sum of signed solid angles / 4 pi): 1 inside a closed
// outward mesh, 0 outside, and it degrades gracefully for small holes, unlike ray parity.
double windingNumber(const TriangleMesh& mesh, const Vector3d& p) {
  double omega = 0;
  for (const auto& tri : mesh.triangles) {
    const Vector3d a = vertex(mesh, tri[0]) - p, b = vertex(mesh, tri[1]) - p, c = vertex(mesh, tri[2]) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    omega += 2 * std::atan2(num, den);
  }
  constexpr double kPi = 3.14159265358979323846;
  return omega / (4 * kPi);
}

Eigen::AlignedBox3d worldBounds(const OrientedBox& b) {
  Eigen::AlignedBox3d out;
  for (int k = 0; k < 8; ++k) {
    const Vector3d corner((k & 1 ? 0.5 : -0.5) * b.size.x(), (k & 2 ? 0.5 : -0.5) * b.size.y(),
                          (k & 4 ? 0.5 : -0.5) * b.size.z());
    out.extend(b.center + b.rotation * corner);
  }
  return out;
}

Eigen::AlignedBox3d toDouble(const Eigen::AlignedBox3f& b) {
  return b.isEmpty() ? Eigen::AlignedBox3d() : Eigen::AlignedBox3d(b.min().cast<double>(), b.max().cast<double>());
}

std::string cm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f cm", metres * 100);
  return buf;
}

void addReason(std::string& reason, const std::string& more) { reason += (reason.empty() ? "" : "; ") + more; }

}  // namespace

std::vector<Vector3d> sampleSurface(const TriangleMesh& mesh, double spacing) {
  if (!(spacing > 0)) throw std::invalid_argument("sampleSurface: spacing must be positive");
  std::vector<Vector3d> out;
  out.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) out.push_back(v.cast<double>());
  for (const auto& tri : mesh.triangles)
    sampleTriangle(vertex(mesh, tri[0]), vertex(mesh, tri[1]), vertex(mesh, tri[2]), spacing, out);
  return out;
}

std::vector<std::vector<int>> directBlockers(const std::vector<TriangleMesh>& objects, double tolerance,
                                             double spacing) {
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
  std::vector<std::vector<int>> direct(n);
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
  return direct;
}

std::vector<int> allBlockers(const std::vector<std::vector<int>>& direct, int target) {
  const int n = static_cast<int>(direct.size());
  if (target < 0 || target >= n) throw std::out_of_range("allBlockers: target " + std::to_string(target) + " out of range");
  std::vector<char> seen(n, 0);
  std::vector<int> stack{target}, out;
  seen[target] = 1;
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    for (int j : direct[k]) {
      if (j < 0 || j >= n) throw std::out_of_range("allBlockers: blocker " + std::to_string(j) + " out of range");
      if (seen[j]) continue;
      seen[j] = 1;
      out.push_back(j);
      stack.push_back(j);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::vector<int>> withoutInterlocks(const std::vector<std::vector<int>>& direct) {
  const int n = static_cast<int>(direct.size());
  std::vector<std::vector<int>> out(direct.size());
  for (int i = 0; i < n; ++i)
    for (int j : direct[i]) {
      if (j < 0 || j >= n) throw std::out_of_range("withoutInterlocks: blocker " + std::to_string(j) + " out of range");
      if (std::find(direct[j].begin(), direct[j].end(), i) == direct[j].end()) out[i].push_back(j);
    }
  return out;
}

bool liftable(int i, const std::vector<std::vector<int>>& direct, const std::vector<char>& removed) {
  if (i < 0 || i >= static_cast<int>(direct.size()))
    throw std::out_of_range("liftable: object " + std::to_string(i) + " out of range");
  return std::all_of(direct[i].begin(), direct[i].end(),
                     [&](int j) { return j >= 0 && j < static_cast<int>(removed.size()) && removed[j]; });
}

GraspCheck checkGrasp(const GraspCandidate& g, const GripperModel& gripper, int object,
                      const std::vector<TriangleMesh>& objects, const std::vector<TriangleMesh>& obstacles,
                      double spacing) {
  if (object < 0 || object >= static_cast<int>(objects.size()))
    throw std::out_of_range("checkGrasp: object " + std::to_string(object) + " out of range");
  if (!(spacing > 0)) throw std::invalid_argument("checkGrasp: spacing must be positive");
  GraspCheck out;
  const Eigen::Isometry3d& tcp = g.pose;
  const Eigen::Isometry3d local = tcp.inverse();
  const double half = 0.5 * g.opening;
  struct Part {
    const char* name;
    OrientedBox box;
  };
  const Part parts[3] = {{"+x finger", gripper.fingerBox(tcp, g.opening, +1)},
                         {"-x finger", gripper.fingerBox(tcp, g.opening, -1)},
                         {"palm", gripper.palmBox(tcp)}};
  Eigen::AlignedBox3d near;
  for (const Part& p : parts) near.extend(worldBounds(p.box));
  near.extend(near.min() - Vector3d::Constant(spacing));
  near.extend(near.max() + Vector3d::Constant(spacing));

  // Closing: the grasped object's samples in the slab the jaws sweep (finger width along
  // y, finger length along z), over the gap and the two fingers along x.
  std::vector<Vector3d> pts;
  sampleNear(objects[object], spacing, near, pts);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vector3d& w : pts) {
    const Vector3d p = local * w;
    if (std::abs(p.y()) > 0.5 * gripper.finger_width || p.z() > 0 || p.z() < -gripper.finger_length) continue;
    if (std::abs(p.x()) > half + gripper.finger_thickness) continue;
    lo = std::min(lo, p.x());
    hi = std::max(hi, p.x());
    if (std::abs(p.x()) <= half) ++out.points_between;
  }
  out.extent = out.points_between > 0 ? hi - lo : 0;
  if (!(g.opening > 0) || g.opening > gripper.max_opening + 1e-9)
    addReason(out.reason, "opening: " + cm(g.opening) + " outside the gripper's 0 to " + cm(gripper.max_opening));
  else if (out.points_between == 0)
    addReason(out.reason, "closing: nothing of object " + std::to_string(object) + " between the jaws");
  else if (out.extent >= g.opening)
    addReason(out.reason, "closing: object " + std::to_string(object) + " spans " + cm(out.extent) +
                              " across the jaws, opening " + cm(g.opening));
  else
    out.closes = true;

  // Collision: other objects first, then obstacles, then the grasped object itself, so the
  // report names the most informative culprit.
  std::vector<int> order;
  for (int k = 0; k < static_cast<int>(objects.size()); ++k)
    if (k != object) order.push_back(k);
  for (int k = 0; k < static_cast<int>(obstacles.size()); ++k) order.push_back(-1 - k);
  order.push_back(object);
  for (int code : order) {
    const bool obstacle = code < 0;
    const TriangleMesh& mesh = obstacle ? obstacles[-1 - code] : objects[code];
    const Eigen::AlignedBox3d mb = toDouble(bounds(mesh));
    if (mb.isEmpty() || !mb.intersects(near)) continue;
    const std::string who = obstacle ? "obstacle " + std::to_string(-1 - code)
                            : code == object ? "the grasped object " + std::to_string(code)
                                             : "object " + std::to_string(code);
    const char* hit = nullptr;
    pts.clear();
    sampleNear(mesh, spacing, near, pts);
    for (const Vector3d& w : pts) {
      for (const Part& p : parts)
        if (p.box.contains(w)) {
          hit = p.name;
          break;
        }
      if (hit) break;
    }
    std::string how = " hits ";
    // A part wholly inside an object leaves no surface sample in its box. Only objects
    // are closed solids; an open obstacle (a floor quad) has no inside to speak of.
    if (!hit && !obstacle)
      for (const Part& p : parts)
        if (mb.contains(p.box.center) && windingNumber(mesh, p.box.center) > 0.5) {
          hit = p.name;
          how = " is inside ";
          break;
        }
    if (hit) {
      out.collides = true;
      out.colliding_object = obstacle ? -2 : code;
      addReason(out.reason, std::string("collision: ") + hit + how + who);
      break;
    }
  }
  return out;
}

}  // namespace pilepick
