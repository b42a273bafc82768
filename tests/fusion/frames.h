#pragma once
// Frames rendered in code for the fusion tests: boxes at known poses, the default scene.
#include <string>
#include <utility>
#include <vector>

#include "pilepick/core/frame.h"
#include "pilepick/core/instances.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/scene/shapes.h"
#include "pilepick/sensor/depth_camera.h"
#include "bodies.h"
#include "temp_dir.h"

namespace pilepick::testing {

inline Body boxBody(double sx, double sy, double sz, const Eigen::Vector3d& centre, std::uint16_t instance) {
  return placedBody(shapes::box(sx, sy, sz), centre, instance);
}

inline CameraModel overheadCamera() {
  CameraModel c;
  c.near = 0.1;
  c.far = 2.0;
  c.pose = lookAt({0.03, -0.02, 0.6}, {0, 0, 0});
  return c;
}

/// What the overhead camera sees of `bodies`.
inline Frame overheadFrame(std::vector<Body> bodies) { return DepthCamera(overheadCamera(), std::move(bodies)).render(); }

/// Full masks of every object with at least one pixel, with no visible masks: fusion
/// must find who owns the overlaps itself. `index_of[k]` is the frame object of instance k.
inline Instances fullMasksOnly(const Frame& frame, std::vector<int>* index_of = nullptr) {
  Instances out;
  for (std::size_t i = 0; i < frame.objects.size(); ++i) {
    if (countPixels(frame.objects[i].full) == 0) continue;
    Instance inst;
    inst.class_id = frame.objects[i].class_id;
    inst.full = frame.objects[i].full;
    inst.box = boundingBox(inst.full);
    out.push_back(inst);
    if (index_of) index_of->push_back(static_cast<int>(i));
  }
  return out;
}

/// `m` shaved by `r` pixels (a pixel stays when its (2r+1)^2 neighbourhood is set): a
/// learned mask that stops short of its object's edge.
inline Mask shaved(const Mask& m, int r) {
  Mask out(m.width, m.height, 1, 0);
  for (int v = r; v < m.height - r; ++v)
    for (int u = r; u < m.width - r; ++u) {
      bool all = true;
      for (int dv = -r; dv <= r && all; ++dv)
        for (int du = -r; du <= r && all; ++du) all = m.at(u + du, v + dv) != 0;
      out.at(u, v) = all;
    }
  return out;
}

inline Frame demoFrame() {
  const Catalog catalog = Catalog::load(sourcePath("configs/catalog.yaml"));
  return renderScene(loadScene(sourcePath("datasets/scenes/demo.yaml"), catalog), catalog);
}

}  // namespace pilepick::testing
