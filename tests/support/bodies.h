#pragma once
// Bodies for the synthetic camera, built in a line: a mesh placed at a point.
#include <string>

#include "pilepick/core/mesh.h"
#include "pilepick/sensor/depth_camera.h"

namespace pilepick::testing {

inline Body placedBody(const TriangleMesh& local, const Eigen::Vector3d& at, std::uint16_t instance) {
  Body b;
  b.pose = Eigen::Isometry3d(Eigen::Translation3d(at));
  b.mesh = transformed(local, b.pose);
  b.local_box = bounds(local);
  b.instance = instance;
  b.class_name = "thing" + std::to_string(instance);
  return b;
}

}  // namespace pilepick::testing
