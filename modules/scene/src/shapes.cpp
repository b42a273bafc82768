#include "pilepick/scene/shapes.h"

#include <cmath>
#include <stdexcept>

namespace pilepick::shapes {
namespace {

using Tri = Eigen::Matrix<std::uint32_t, 3, 1>;

// Flips every triangle when the mesh encloses negative volume, so generators can
// trace profiles in either direction.
void orientOutward(TriangleMesh& m) {
  if (signedVolume(m) < 0)
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
}

}  // namespace

TriangleMesh box(double sx, double sy, double sz) {
  TriangleMesh m;
  const float hx = sx / 2, hy = sy / 2, hz = sz / 2;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? hx : -hx, i & 2 ? hy : -hy, i & 4 ? hz : -hz);
  // Two triangles per face, wound counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  orientOutward(m);
  return m;
}

TriangleMesh revolution(const std::vector<std::pair<double, double>>& profile, int segments) {
  if (profile.size() < 3 || profile.front().first != 0 || profile.back().first != 0)
    throw std::invalid_argument("revolution: profile must start and end on the axis");
  if (segments < 3) throw std::invalid_argument("revolution: need at least 3 segments");
  TriangleMesh m;
  const auto n = static_cast<std::uint32_t>(segments);
  const auto rings = static_cast<std::uint32_t>(profile.size() - 2);
  // Vertex 0 and 1: the two poles; then one ring of n vertices per inner profile point.
  m.vertices.emplace_back(0.f, 0.f, static_cast<float>(profile.front().second));
  m.vertices.emplace_back(0.f, 0.f, static_cast<float>(profile.back().second));
  for (std::uint32_t r = 0; r < rings; ++r) {
    const auto [radius, z] = profile[r + 1];
    for (std::uint32_t k = 0; k < n; ++k) {
      const double a = 2 * M_PI * k / n;
      m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
    }
  }
  auto ring = [n](std::uint32_t r, std::uint32_t k) { return 2 + r * n + k % n; };
  for (std::uint32_t k = 0; k < n; ++k) {
    m.triangles.emplace_back(0, ring(0, k + 1), ring(0, k));
    m.triangles.emplace_back(1, ring(rings - 1, k), ring(rings - 1, k + 1));
    for (std::uint32_t r = 0; r + 1 < rings; ++r) {
      m.triangles.emplace_back(ring(r, k), ring(r, k + 1), ring(r + 1, k + 1));
      m.triangles.emplace_back(ring(r, k), ring(r + 1, k + 1), ring(r + 1, k));
    }
  }
  orientOutward(m);
  return m;
}

TriangleMesh cylinder(double radius, double height, int segments) {
  return revolution({{0, -height / 2}, {radius, -height / 2}, {radius, height / 2}, {0, height / 2}}, segments);
}

TriangleMesh vessel(double bottom_radius, double top_radius, double height, double wall,
                    double rounding, int segments, std::vector<ConvexPart>* parts) {
  if (wall <= 0 || wall * 2 >= std::min(bottom_radius, top_radius) || wall >= height)
    throw std::invalid_argument("vessel: wall too thick for its size");
  // Outer wall from the foot up to the rim, then the inner wall back down; the
  // rounding blends a straight taper with a quarter circle (a bowl's belly).
  const int steps = 12;
  std::vector<std::pair<double, double>> outer;
  for (int i = 0; i <= steps; ++i) {
    const double s = static_cast<double>(i) / steps;
    const double straight = bottom_radius + (top_radius - bottom_radius) * s;
    const double curved = bottom_radius + (top_radius - bottom_radius) * std::sin(s * M_PI / 2);
    outer.emplace_back(straight + rounding * (curved - straight), height * s);
  }
  // The inner wall runs back down from the rim to the inner floor at z = wall.
  std::vector<std::pair<double, double>> profile{{0, 0}};
  profile.insert(profile.end(), outer.begin(), outer.end());
  for (int i = steps; i > 0 && outer[i].second > wall; --i) profile.emplace_back(outer[i].first - wall, outer[i].second);
  const double s_floor = wall / height;  // outer radius at the inner floor's height
  const double r_floor = bottom_radius + (top_radius - bottom_radius) *
                                             (s_floor + rounding * (std::sin(s_floor * M_PI / 2) - s_floor));
  profile.emplace_back(r_floor - wall, wall);
  profile.emplace_back(0, wall);
  TriangleMesh m = revolution(profile, segments);
  if (parts) {
    // Base: the slab between the foot ring and the inner floor's ring.
    constexpr int kSectors = 8, kBands = 2;
    auto ring = [](double r, double z, double a) {
      return Eigen::Vector3f(r * std::cos(a), r * std::sin(a), z);
    };
    ConvexPart base;
    for (int k = 0; k < kSectors; ++k) {
      const double a = 2 * M_PI * k / kSectors;
      base.push_back(ring(bottom_radius, 0, a));
      base.push_back(ring(r_floor - wall, wall, a));
    }
    parts->push_back(base);
    // Wall: patches of 1/kBands of the profile by 1/kSectors of the turn. Each holds the
    // outer and inner surface at the sector's two edges and the outer surface at its
    // middle, so that its hull covers the outside of the wall and fills little cavity.
    for (int j = 0; j < kBands; ++j)
      for (int k = 0; k < kSectors; ++k) {
        ConvexPart patch;
        const double a0 = 2 * M_PI * k / kSectors, a1 = 2 * M_PI * (k + 1) / kSectors;
        for (int i = j * steps / kBands; i <= (j + 1) * steps / kBands; ++i) {
          const auto [r, z] = outer[i];
          for (double a : {a0, a1}) {
            patch.push_back(ring(r, z, a));
            patch.push_back(ring(std::max(r - wall, 0.0), std::max(z, wall), a));
          }
          patch.push_back(ring(r, z, (a0 + a1) / 2));
        }
        parts->push_back(patch);
      }
  }
  centre(m, parts);
  return m;
}

TriangleMesh handle(double arc, double tube, int segments, std::vector<ConvexPart>* parts) {
  TriangleMesh m;
  const int along = segments / 2, around = std::max(8, segments / 4);
  for (int i = 0; i <= along; ++i) {
    const double a = -M_PI / 2 + M_PI * i / along;  // from bottom, out to +x, up to top
    const Eigen::Vector3d c(arc * std::cos(a), 0, arc * std::sin(a));
    const Eigen::Vector3d radial(std::cos(a), 0, std::sin(a));
    for (int k = 0; k < around; ++k) {
      const double b = 2 * M_PI * k / around;
      const Eigen::Vector3d p = c + tube * (std::cos(b) * radial + std::sin(b) * Eigen::Vector3d::UnitY());
      m.vertices.push_back(p.cast<float>());
    }
  }
  auto idx = [around](int i, int k) { return static_cast<std::uint32_t>(i * around + (k % around)); };
  for (int i = 0; i < along; ++i)
    for (int k = 0; k < around; ++k) {
      m.triangles.emplace_back(idx(i, k), idx(i + 1, k + 1), idx(i + 1, k));
      m.triangles.emplace_back(idx(i, k), idx(i, k + 1), idx(i + 1, k + 1));
    }
  // Caps: a fan around the centre of each end circle.
  for (int end = 0; end < 2; ++end) {
    const int i = end ? along : 0;
    const double a = -M_PI / 2 + M_PI * i / along;
    m.vertices.emplace_back(arc * std::cos(a), 0, arc * std::sin(a));
    const auto c = static_cast<std::uint32_t>(m.vertices.size() - 1);
    for (int k = 0; k < around; ++k)
      if (end)
        m.triangles.emplace_back(c, idx(i, k), idx(i, k + 1));
      else
        m.triangles.emplace_back(c, idx(i, k + 1), idx(i, k));
  }
  orientOutward(m);
  if (parts) {
    // Four pieces along the arc, each the hull of the tube rings that bound it.
    for (int piece = 0; piece < 4; ++piece) {
      ConvexPart p;
      for (int i = piece * along / 4; i <= (piece + 1) * along / 4; ++i)
        for (int k = 0; k < around; ++k) p.push_back(m.vertices[idx(i, k)]);
      parts->push_back(p);
    }
  }
  return m;
}

TriangleMesh bottle(double radius, double height, double neck_radius, double neck_height,
                    double flatten, int segments) {
  const double body = height - neck_height;
  const double shoulder = std::min(radius, body * 0.25);
  std::vector<std::pair<double, double>> profile{{0, 0}, {radius * 0.92, 0}, {radius, radius * 0.08}};
  const double body_top = body - shoulder;
  profile.emplace_back(radius, body_top);
  for (int i = 1; i <= 5; ++i) {
    const double a = M_PI / 2 * i / 5;
    profile.emplace_back(neck_radius + (radius - neck_radius) * std::cos(a), body_top + shoulder * std::sin(a));
  }
  profile.emplace_back(neck_radius, height);
  profile.emplace_back(0, height);
  TriangleMesh m = revolution(profile, segments);
  for (auto& v : m.vertices) v.y() *= static_cast<float>(flatten);
  centre(m);
  return m;
}

Eigen::Vector3f centre(TriangleMesh& mesh, std::vector<ConvexPart>* parts) {
  const Eigen::Vector3f offset = -bounds(mesh).center();
  for (auto& v : mesh.vertices) v += offset;
  if (parts) translate(*parts, offset);
  return offset;
}

void translate(std::vector<ConvexPart>& parts, const Eigen::Vector3f& offset) {
  for (auto& part : parts)
    for (auto& p : part) p += offset;
}

}  // namespace pilepick::shapes
