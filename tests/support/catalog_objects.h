#pragma once
// The project's catalog, loaded once per test program, and objects of it placed by hand.
#include <string>

#include <Eigen/Geometry>

#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "temp_dir.h"

namespace pilepick::testing {

inline const Catalog& projectCatalog() {
  static const Catalog c = Catalog::load(sourcePath("configs/catalog.yaml"));
  return c;
}

inline SceneObject objectAt(const std::string& name, const Eigen::Vector3d& p,
                            const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  SceneObject o;
  o.class_name = name;
  o.class_id = projectCatalog().find(name)->id;
  o.pose = Eigen::Translation3d(p) * q;
  return o;
}

}  // namespace pilepick::testing
