#pragma once
/// \file
/// \brief The object in a photo on a plain background, as the thesis's 2D data tool found
/// it: Canny edges, the largest outer contour, filled. Canny fails on some photos, so each
/// result says why it looks doubtful and a person reviews it.
#include <cstdint>
#include <string>

#include "pilepick/core/extract_settings.h"
#include "pilepick/core/image.h"
#include "pilepick/core/mask.h"

namespace pilepick {

/// \brief One photo's object.
struct Extraction {
  Mask mask;         ///< the photo's size, 1 on the object
  PixelBox box;      ///< of the mask
  std::string doubt; ///< why a person should look at it ("" when nothing is doubtful)
};

/// \brief The object of `photo` (RGB). Never throws on a photo's content: a photo without
/// an object gives an empty mask and says so in `doubt`.
Extraction extractObject(const Image<std::uint8_t>& photo, const ExtractSettings& settings);

}  // namespace pilepick
