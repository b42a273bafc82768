#pragma once
// The `noise` key of a config: the depth camera's noise model (DepthNoise), on when the
// block is given unless `enabled: false`. A dataset preset may also give `share` (the
// fraction of images rendered with it) and `jitter` (how far each noisy image's parameters
// stray, relative); other configs refuse them.
#include "pilepick/config/yaml_field.h"
#include "pilepick/core/camera.h"

namespace pilepick {

struct NoiseMix {
  double share = 1;   ///< images rendered with noise
  double jitter = 0;  ///< relative spread of axial_a, axial_b and lateral_px per noisy image
};

inline void readDepthNoise(const yaml::Field& root, DepthNoise& d, NoiseMix* mix = nullptr) {
  if (!root.has("noise")) return;
  const yaml::Field n = root["noise"];
  if (mix) n.requireMapWith({"enabled", "axial_a", "axial_b", "axial_z0", "lateral_px", "edge_threshold", "edge_dropout", "share", "jitter"});
  else n.requireMapWith({"enabled", "axial_a", "axial_b", "axial_z0", "lateral_px", "edge_threshold", "edge_dropout"});
  d.enabled = n.getBool("enabled", true);
  d.axial_a = yaml::boundedDouble(n, "axial_a", d.axial_a, 0, 1);
  d.axial_b = yaml::boundedDouble(n, "axial_b", d.axial_b, 0, 1);
  d.axial_z0 = yaml::boundedDouble(n, "axial_z0", d.axial_z0, 0, 10);
  d.lateral_px = yaml::boundedDouble(n, "lateral_px", d.lateral_px, 0, 10);
  d.edge_threshold = yaml::boundedDouble(n, "edge_threshold", d.edge_threshold, 0, 1);
  d.edge_dropout = yaml::boundedDouble(n, "edge_dropout", d.edge_dropout, 0, 1);
  if (mix) {
    mix->share = yaml::boundedDouble(n, "share", mix->share, 0, 1);
    mix->jitter = yaml::boundedDouble(n, "jitter", mix->jitter, 0, 0.9);
  }
}

}  // namespace pilepick
