#pragma once
/// \file
/// \brief What a generated dataset holds: how many piles of which objects, how the
/// camera varies around its nominal top-down view, and the jitter of light and colour.
#include <cstdint>
#include <string>
#include <vector>

#include "pilepick/core/arrangements.h"
#include "pilepick/core/camera.h"

namespace pilepick {

/// \brief A dataset preset (configs/datagen/*.yaml).
struct DatasetConfig {
  std::string name;
  std::string split = "train";          ///< BOP split folder and COCO file suffix
  int piles = 10;
  int views_per_pile = 1;               ///< camera poses rendered of each settled pile
  int objects = 9;                      ///< per pile
  std::vector<std::string> classes;     ///< drawn from uniformly
  std::uint64_t seed = 0;
  CameraModel camera;                   ///< intrinsics, range and noise; the pose is drawn
  double noise_share = 1;               ///< with noise enabled: images rendered with it
  double noise_jitter = 0;              ///< relative spread of the noise parameters per noisy image
  Arrangements arrangements;            ///< objects placed, not dropped
  double camera_distance = 0.6;         ///< from the bin floor's centre, metres
  double max_tilt_deg = 15;             ///< off the vertical
  double target_jitter = 0.02;          ///< metres, of the point looked at
  double lighting_jitter = 0.15;        ///< relative change of ambient and diffuse light
  double colour_jitter = 0.08;          ///< relative change of each object's colour
  double min_visible_fraction = 0.0075; ///< visible area / image area below this: ignore
};

/// \brief Reads and validates a preset; class names are checked against `known_classes`
/// (Catalog::classNames), which `classes: all` stands for. Throws InputError ("file: field: problem").
DatasetConfig loadDatasetConfig(const std::string& path, const std::vector<std::string>& known_classes);

}  // namespace pilepick
