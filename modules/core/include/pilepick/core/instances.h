#pragma once
/// \file
/// \brief What a segmenter finds in an image: object instances with class, score, box
/// and full (amodal) mask. Masks of different instances may overlap: that overlap is
/// where one object hides another.
#include <vector>

#include "pilepick/core/mask.h"

namespace pilepick {

/// \brief One detected object.
struct Instance {
  int class_id = 0;
  float score = 1.f;
  PixelBox box;   ///< of the full mask
  Mask full;      ///< full (amodal) mask, image-sized
  Mask visible;   ///< visible mask when the segmenter gives one, else empty
  /// The part of the full mask the segmenter is sure of, when it says (a learned mask cut
  /// at a higher probability); empty: all of it.
  Mask sure;
};

/// \brief The instances of one image.
using Instances = std::vector<Instance>;

}  // namespace pilepick
