#include "footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pilepick::footprint {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

std::array<Eigen::Vector3d, 8> corners(const OrientedBox& box) {
  std::array<Eigen::Vector3d, 8> out;
  const Eigen::Vector3d half = 0.5 * box.size;
  for (int i = 0; i < 8; ++i)
    out[i] = box.center + box.rotation * Eigen::Vector3d(i & 1 ? half.x() : -half.x(), i & 2 ? half.y() : -half.y(),
                                                         i & 4 ? half.z() : -half.z());
  return out;
}

double top(const OrientedBox& box) {
  double z = -std::numeric_limits<double>::infinity();
  for (const auto& c : corners(box)) z = std::max(z, c.z());
  return z;
}

double bottom(const OrientedBox& box) {
  double z = std::numeric_limits<double>::infinity();
  for (const auto& c : corners(box)) z = std::min(z, c.z());
  return z;
}

bool valid(const OrientedBox& box) { return box.size.allFinite() && box.size.x() > 0 && box.size.y() > 0; }

Polygon hull(std::vector<Eigen::Vector2d> pts) {
  pts.erase(std::remove_if(pts.begin(), pts.end(), [](const Eigen::Vector2d& p) { return !p.allFinite(); }),
            pts.end());
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (pts.size() < 3) return pts;
  Polygon h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {  // lower hull
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 1e-18) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 1e-18) --k;
    h[k++] = pts[i];
  }
  h.resize(k > 1 ? k - 1 : k);
  return h;
}

Polygon ofBox(const OrientedBox& box, double margin) {
  OrientedBox grown = box;
  grown.size += Eigen::Vector3d::Constant(2 * margin);
  std::vector<Eigen::Vector2d> pts;
  for (const auto& c : corners(grown)) pts.push_back(c.head<2>());
  return hull(pts);
}

double area(const Polygon& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return std::abs(0.5 * a);
}

bool contains(const Polygon& p, const Eigen::Vector2d& q) {
  if (p.size() < 3) return false;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (cross(p[i], p[(i + 1) % p.size()], q) < -1e-12) return false;
  return true;
}

Polygon intersect(const Polygon& subject, const Polygon& clip) {
  Polygon out = subject;
  for (std::size_t i = 0; i < clip.size() && !out.empty(); ++i) {
    const Eigen::Vector2d a = clip[i], b = clip[(i + 1) % clip.size()];
    const Polygon in = out;
    out.clear();
    for (std::size_t j = 0; j < in.size(); ++j) {
      const Eigen::Vector2d p = in[j], q = in[(j + 1) % in.size()];
      const double cp = cross(a, b, p), cq = cross(a, b, q);
      if (cp >= 0) out.push_back(p);
      if ((cp >= 0) != (cq >= 0)) out.push_back(p + (q - p) * (cp / (cp - cq)));
    }
  }
  return out;
}

Eigen::Vector2d extent(const Polygon& p, const Eigen::Vector2d& origin, const Eigen::Vector2d& axis) {
  if (p.empty()) return {0, 0};
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& v : p) {
    const double t = (v - origin).dot(axis);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  return {lo, hi};
}

Eigen::Vector2d rectangleSides(const Polygon& p) {
  if (p.size() < 3) return {0, 0};
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d sides(0, 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d e = p[(i + 1) % p.size()] - p[i];
    if (e.norm() < 1e-12) continue;
    const Eigen::Vector2d u = e.normalized(), v(-u.y(), u.x());
    const Eigen::Vector2d a = extent(p, p[i], u), b = extent(p, p[i], v);
    const double w = a.y() - a.x(), h = b.y() - b.x();
    if (w * h < best) {
      best = w * h;
      sides = {std::max(w, h), std::min(w, h)};
    }
  }
  return sides;
}

Polygon rectangle(const Eigen::Vector2d& center, const Eigen::Vector2d& axis, double length, double width) {
  const Eigen::Vector2d u = axis.normalized() * (0.5 * length);
  const Eigen::Vector2d v = Eigen::Vector2d(-axis.y(), axis.x()).normalized() * (0.5 * width);
  return {center - u - v, center + u - v, center + u + v, center - u + v};
}

}  // namespace pilepick::footprint
