#pragma once
// Hand-built piles for the decision tests: box-shaped segments whose visible top face is
// sampled on a grid, and an occupancy made of boxes (each owned by a segment or by nobody).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "pilepick/core/occlusion_graph.h"
#include "pilepick/core/occupancy_query.h"
#include "pilepick/core/segments.h"

namespace pilepick::testing {

// A box-shaped object lying flat: `length` along its yaw direction, `width` across, from
// z = bottom (what it rests on) to z = top; its top face seen as points every `spacing` m.
inline Segment boxSegment(int class_id, const std::string& name, Eigen::Vector2d center, double length, double width,
                          double bottom, double top, double yaw = 0, double spacing = 0.004) {
  Segment s;
  s.class_id = class_id;
  s.class_name = name;
  const Eigen::Quaterniond rot(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  const int nu = static_cast<int>(std::lround(length / spacing)), nv = static_cast<int>(std::lround(width / spacing));
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const Eigen::Vector3d local(-0.5 * length + length * i / nu, -0.5 * width + width * j / nv, 0);
      const Eigen::Vector3d p = Eigen::Vector3d(center.x(), center.y(), top) + rot * local;
      s.points.push_back(p.cast<float>());
      s.normals.push_back(Eigen::Vector3f::UnitZ());
    }
  s.full_box.center = Eigen::Vector3d(center.x(), center.y(), 0.5 * (bottom + top));
  s.full_box.size = Eigen::Vector3d(length, width, top - bottom);
  s.full_box.rotation = rot;
  s.box = s.full_box;
  s.box.center.z() = top;
  s.box.size.z() = 0;
  s.centroid = Eigen::Vector3d(center.x(), center.y(), top);
  s.top = s.centroid;
  return s;
}

// Removes the points of `s` that `cover` hides from above and updates what depends on them,
// as fusion would see a segment lying under another.
inline void hideUnder(Segment& s, const Segment& cover) {
  const std::size_t before = s.points.size();
  std::vector<Eigen::Vector3f> kept;
  for (const auto& p : s.points) {
    const Eigen::Vector3d local = cover.full_box.rotation.conjugate() * (p.cast<double>() - cover.full_box.center);
    if (std::abs(local.x()) > 0.5 * cover.full_box.size.x() || std::abs(local.y()) > 0.5 * cover.full_box.size.y())
      kept.push_back(p);
  }
  s.points = kept;
  s.normals.assign(kept.size(), Eigen::Vector3f::UnitZ());
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : kept) c += p.cast<double>();
  if (!kept.empty()) s.centroid = c / static_cast<double>(kept.size());
  s.hidden_fraction = 1 - (1 - s.hidden_fraction) * double(kept.size()) / double(before);
}

inline OcclusionEdge edge(int occluder, int occludee, int overlap_px = 400, bool ambiguous = false) {
  OcclusionEdge e;
  e.occluder = occluder;
  e.occludee = occludee;
  e.overlap_px = overlap_px;
  e.occluder_front_px = ambiguous ? overlap_px / 2 : overlap_px;
  e.occludee_front_px = overlap_px - e.occluder_front_px;
  e.depth_gap = 0.03;
  e.ambiguous = ambiguous;
  return e;
}

// True when the two boxes overlap or touch (separating-axis test, 15 axes).
inline bool intersects(const OrientedBox& a, const OrientedBox& b) {
  const Eigen::Matrix3d ra = a.rotation.toRotationMatrix(), rb = b.rotation.toRotationMatrix();
  const Eigen::Vector3d ha = 0.5 * a.size, hb = 0.5 * b.size, d = b.center - a.center;
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 3; ++i) {
    axes.push_back(ra.col(i));
    axes.push_back(rb.col(i));
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d c = ra.col(i).cross(rb.col(j));
      if (c.norm() > 1e-9) axes.push_back(c.normalized());
    }
  }
  for (const auto& l : axes) {
    double pa = 0, pb = 0;
    for (int i = 0; i < 3; ++i) {
      pa += ha(i) * std::abs(ra.col(i).dot(l));
      pb += hb(i) * std::abs(rb.col(i).dot(l));
    }
    if (std::abs(d.dot(l)) > pa + pb + 1e-12) return false;
  }
  return true;
}

// Occupancy made of boxes; a box owned by segment k does not count when k is ignored.
class BoxOccupancy : public OccupancyQuery {
public:
  struct Owned {
    OrientedBox box;
    int segment = -1;
  };
  void add(const OrientedBox& box, int segment = -1) { boxes_.push_back({box, segment}); }
  // Every segment's full box, owned by it.
  void addSegments(const Segments& segments) {
    for (int i = 0; i < static_cast<int>(segments.size()); ++i) add(segments[i].full_box, i);
  }
  bool blocked(const OrientedBox& box, int ignore_segment = -1) const override {
    ++queries_;
    for (const auto& o : boxes_)
      if ((ignore_segment < 0 || o.segment != ignore_segment) && intersects(o.box, box)) return true;
    return false;
  }
  std::vector<int> occupants(const OrientedBox& box, int ignore_segment = -1) const override {
    std::vector<int> out;
    for (const auto& o : boxes_)
      if (o.segment >= 0 && o.segment != ignore_segment && intersects(o.box, box)) out.push_back(o.segment);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
  int queries() const { return queries_; }

private:
  std::vector<Owned> boxes_;
  mutable int queries_ = 0;
};

inline OrientedBox aabb(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  OrientedBox b;
  b.center = 0.5 * (lo + hi);
  b.size = hi - lo;
  return b;
}

}  // namespace pilepick::testing
