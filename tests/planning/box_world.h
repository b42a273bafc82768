#pragma once
// Hand-built worlds for the planning tests: axis-aligned boxes on the bin floor, seen by
// a camera straight above, turned into the occupancy perception would make of them
// (tops occupied, everything under a top unknown).
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "pilepick/core/camera.h"
#include "pilepick/core/image.h"
#include "pilepick/core/segments.h"
#include "pilepick/occupancy/occupancy_map.h"

namespace pilepick::testing {

struct BoxWorld {
  struct Solid {
    Eigen::Vector3d lo, hi;
    int segment = -1;  // -1: nobody's (clutter)
  };
  std::vector<Solid> solids;
  Segments segments;

  // A box-shaped object owned by a new segment; returns its index.
  int object(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const std::string& name = "box") {
    const int index = static_cast<int>(segments.size());
    solids.push_back({lo, hi, index});
    Segment s;
    s.class_name = name;
    s.class_id = 1;
    s.full_box.center = 0.5 * (lo + hi);
    s.full_box.size = hi - lo;
    s.box = s.full_box;
    s.top = Eigen::Vector3d(s.full_box.center.x(), s.full_box.center.y(), hi.z());
    s.centroid = s.top;
    segments.push_back(s);
    return index;
  }
  void clutter(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) { solids.push_back({lo, hi, -1}); }

  static CameraModel camera() {
    CameraModel c;
    // Wide enough to see the whole bin up to 25 cm: nothing is unknown but what lies under a top.
    c.width = 320, c.height = 240, c.fx = c.fy = 180, c.cx = 160, c.cy = 120;
    c.near = 0.05;
    c.pose = lookAt({0, 0, 0.6}, {0, 0, 0}, {0, 1, 0});
    return c;
  }

  // Depth and labels of the camera's rays against the boxes and the floor z = 0 (slab test).
  OccupancyMap map(const Bounds3& bounds = {{-0.21, -0.16, -0.01}, {0.21, 0.16, 0.25}}, double resolution = 0.005) const {
    const CameraModel c = camera();
    Image<float> depth(c.width, c.height, 1, 0.f);
    Image<std::uint16_t> labels(c.width, c.height, 1, 0);
    const Eigen::Vector3d o = c.pose.translation();
    for (int v = 0; v < c.height; ++v)
      for (int u = 0; u < c.width; ++u) {
        const Eigen::Vector3d d = c.pose.linear() * Eigen::Vector3d((u + 0.5 - c.cx) / c.fx, (v + 0.5 - c.cy) / c.fy, 1);
        double best = -o.z() / d.z();  // the floor
        int who = 0;
        for (const Solid& s : solids) {
          double t0 = 0, t1 = std::numeric_limits<double>::infinity();
          for (int a = 0; a < 3; ++a) {
            const double ta = (s.lo[a] - o[a]) / d[a], tb = (s.hi[a] - o[a]) / d[a];
            t0 = std::max(t0, std::min(ta, tb));
            t1 = std::min(t1, std::max(ta, tb));
          }
          if (t0 <= t1 && t0 < best) best = t0, who = s.segment + 1;
        }
        depth.data[v * c.width + u] = static_cast<float>(best);  // d's camera z is 1: t is Z-depth
        labels.data[v * c.width + u] = static_cast<std::uint16_t>(who);
      }
    return OccupancyMap::fromDepth(depth, c, labels, bounds, {resolution, 1});
  }
};

// A top-down tool pose (tool z = world -z) at `p`, the closing axis turned `yaw` from world x.
inline Eigen::Isometry3d topDown(const Eigen::Vector3d& p, double yaw = 0) {
  Eigen::Isometry3d t = Eigen::Translation3d(p) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  return t;
}

}  // namespace pilepick::testing
