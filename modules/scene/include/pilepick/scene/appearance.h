#pragma once
/// \file
/// \brief How an object class looks in RGB: a base colour and a procedural label, so
/// that classes can be told apart by colour and pattern as on real packaging.
#include <Eigen/Geometry>

namespace pilepick {

/// \brief Where the label colour replaces the base colour.
enum class LabelPattern {
  Solid,    ///< no label
  Band,     ///< the band from..to of the object's height (a can's wrap)
  Stripes,  ///< `count` horizontal stripes
  Sectors,  ///< `count` vertical stripes round the axis
  Checker,  ///< 3D checkerboard, `count` cells along the longest side
  Dots,     ///< dots on a grid, `count` cells along the longest side
  Split,    ///< the top from..1 of the height (a sponge's scrub layer, a cap)
};

/// \brief Base colour, label colour and label pattern of a class (linear RGB in [0, 1]).
struct Appearance {
  Eigen::Vector3f colour{0.7f, 0.7f, 0.7f};
  Eigen::Vector3f label_colour{1.f, 1.f, 1.f};
  LabelPattern pattern = LabelPattern::Solid;
  float from = 0.3f, to = 0.7f;
  int count = 6;

  /// \brief Surface colour at `local`, a point in the object's frame; `box` is the
  /// object's local bounding box.
  Eigen::Vector3f albedo(const Eigen::Vector3f& local, const Eigen::AlignedBox3f& box) const;
};

}  // namespace pilepick
