#pragma once
/// \file
/// \brief One look of the depth camera at a pile: the unit of work of every stage.
#include <cstdint>
#include <string>
#include <vector>

#include "pilepick/core/camera.h"
#include "pilepick/core/image.h"
#include "pilepick/core/mask.h"

namespace pilepick {

/// \brief What the renderer knows of one object of the scene, in scene order.
struct FrameObject {
  std::string class_name;
  int class_id = 0;
  Mask full;  ///< amodal mask: every pixel whose ray meets the object, seen or hidden
};

/// \brief Depth, organized cloud, colour and ground-truth labels of one view.
struct Frame {
  CameraModel camera;
  Image<float> depth;             ///< Z-depth in metres, NaN where there is no return
  Image<float> cloud;             ///< 3 channels: x y z in the camera frame, NaN where no return
  Image<std::uint8_t> rgb;        ///< 3 channels, 8 bit
  Image<std::uint16_t> visible;   ///< object index + 1 of the nearest surface, 0 = background
  std::vector<FrameObject> objects;

  /// \brief Visible mask of object `i`: the pixels of the instance map that it owns.
  Mask visibleMask(std::size_t i) const { return maskOfLabel(visible, static_cast<std::uint16_t>(i + 1)); }
};

}  // namespace pilepick
