#include "pilepick/config/dataset_config.h"

#include "class_list.h"
#include "arrangements_field.h"
#include "depth_noise_field.h"
#include "pilepick/config/yaml_field.h"

namespace pilepick {
using yaml::boundedDouble;
using yaml::boundedInt;

DatasetConfig loadDatasetConfig(const std::string& path, const std::vector<std::string>& known_classes) {
  const yaml::Field root = yaml::Field::load(path);
  root.requireMapWith({"name", "split", "piles", "views_per_pile", "objects", "classes", "seed", "camera", "noise", "arrangements",
                       "lighting_jitter", "colour_jitter", "min_visible_fraction"});
  DatasetConfig c;
  c.name = root.require("name").asString();
  c.split = root.getString("split", c.split);
  if (c.split.empty() || c.split.find_first_of("/\\. ") != std::string::npos)
    root["split"].fail("must be a plain folder name");
  c.piles = static_cast<int>(boundedInt(root, "piles", c.piles, 1, 1000000));
  c.views_per_pile = static_cast<int>(boundedInt(root, "views_per_pile", c.views_per_pile, 1, 1000));
  c.objects = static_cast<int>(boundedInt(root, "objects", c.objects, 1, 200));
  const long seed = root.getInt("seed", 0);
  if (seed < 0) root["seed"].fail("must not be negative");
  c.seed = static_cast<std::uint64_t>(seed);
  c.classes = readClassList(root, known_classes);
  if (root.has("camera")) {
    const yaml::Field cam = root["camera"];
    cam.requireMapWith({"width", "height", "fx", "fy", "cx", "cy", "near", "far", "distance", "max_tilt_deg",
                        "target_jitter"});
    c.camera.width = static_cast<int>(boundedInt(cam, "width", c.camera.width, 1, 8192));
    c.camera.height = static_cast<int>(boundedInt(cam, "height", c.camera.height, 1, 8192));
    c.camera.fx = boundedDouble(cam, "fx", c.camera.fx, 1e-6, 1e7);
    c.camera.fy = boundedDouble(cam, "fy", c.camera.fy, 1e-6, 1e7);
    c.camera.cx = cam.getDouble("cx", c.camera.width / 2.0);
    c.camera.cy = cam.getDouble("cy", c.camera.height / 2.0);
    c.camera.near = boundedDouble(cam, "near", c.camera.near, 1e-4, 100);
    c.camera.far = boundedDouble(cam, "far", c.camera.far, c.camera.near, 1000);
    c.camera_distance = boundedDouble(cam, "distance", c.camera_distance, c.camera.near, c.camera.far);
    c.max_tilt_deg = boundedDouble(cam, "max_tilt_deg", c.max_tilt_deg, 0, 60);
    c.target_jitter = boundedDouble(cam, "target_jitter", c.target_jitter, 0, 0.2);
  }
  c.arrangements = readArrangements(root);
  NoiseMix mix;
  readDepthNoise(root, c.camera.noise, &mix);
  c.noise_share = mix.share;
  c.noise_jitter = mix.jitter;
  c.lighting_jitter = boundedDouble(root, "lighting_jitter", c.lighting_jitter, 0, 0.9);
  c.colour_jitter = boundedDouble(root, "colour_jitter", c.colour_jitter, 0, 0.9);
  c.min_visible_fraction = boundedDouble(root, "min_visible_fraction", c.min_visible_fraction, 0, 1);
  return c;
}

}  // namespace pilepick
