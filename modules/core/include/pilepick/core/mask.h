#pragma once
/// \file
/// \brief Binary masks (one byte per pixel, 0 or 1) and the measures taken of them.
#include <cstdint>

#include "pilepick/core/image.h"

namespace pilepick {

/// \brief A binary mask: 0 = outside, 1 = inside.
using Mask = Image<std::uint8_t>;

/// \brief An axis-aligned pixel box as BOP and COCO write it: x, y, width, height.
/// An empty mask gives {-1, -1, 0, 0}, BOP's convention.
struct PixelBox {
  int x = -1, y = -1, width = 0, height = 0;
  bool operator==(const PixelBox& o) const {
    return x == o.x && y == o.y && width == o.width && height == o.height;
  }
};

/// \brief Number of set pixels.
std::size_t countPixels(const Mask& m);

/// \brief Tight box around the set pixels.
PixelBox boundingBox(const Mask& m);

/// \brief True when every set pixel of `inner` is set in `outer` (sizes must match).
bool isSubset(const Mask& inner, const Mask& outer);

/// \brief The mask as an image file stores it: 0 outside, 255 inside.
Image<std::uint8_t> maskTo255(const Mask& m);

/// \brief The mask of pixels whose label equals `label`.
Mask maskOfLabel(const Image<std::uint16_t>& labels, std::uint16_t label);

}  // namespace pilepick
