#pragma once
/// \file
/// \brief 3D object segments: what fusion makes of one instance's masks and the depth
/// cloud. Geometry is in the world frame (z up), metres.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pilepick/core/mask.h"
#include "pilepick/core/oriented_box.h"

namespace pilepick {

/// \brief One object as seen in 3D: its visible surface and an estimate of its whole extent.
struct Segment {
  int instance = -1;         ///< index of the instance it came from
  int class_id = 0;          ///< 0 = class unknown (class-agnostic segmenters)
  std::string class_name;    ///< "object" when the class is unknown
  float score = 1.f;
  Mask full;                 ///< full (amodal) mask, as the segmenter gave it
  Mask visible;              ///< pixels whose surface this object owns, after fusion
  std::vector<Eigen::Vector3f> points;   ///< visible surface, cleaned, world frame
  std::vector<Eigen::Vector3f> normals;  ///< one per point, unit, facing the camera
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< of the visible points
  Eigen::Vector3d top = Eigen::Vector3d::Zero();       ///< highest visible point (world z)
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< mean surface normal
  OrientedBox box;        ///< of the visible points: PCA axes, the third one closest to world z
  OrientedBox full_box;   ///< estimated whole object: the full mask's footprint, visible top to support
  double hidden_fraction = 0;  ///< 1 - visible pixels / full-mask pixels

  /// \brief True when no point survived: the object is known from its mask alone.
  bool hidden() const { return points.empty(); }
};

using Segments = std::vector<Segment>;

}  // namespace pilepick
