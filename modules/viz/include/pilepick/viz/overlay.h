#pragma once
/// \file
/// \brief The picture a person checks first: visible parts filled in an instance
/// colour, full (amodal) outlines drawn over the RGB image, class names written.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "pilepick/core/image.h"
#include "pilepick/core/mask.h"

namespace pilepick {

/// \brief One instance to draw.
struct OverlayInstance {
  Mask full;
  Mask visible;  ///< may be empty
  std::string label;
};

/// \brief A distinct, stable colour for instance `index` (RGB).
std::array<std::uint8_t, 3> instanceColour(std::size_t index);

/// \brief Where a label for `mask` goes: its pixel farthest from the mask's border (for a
/// ring such as a bowl seen from above, on the ring, not in its hole); {-1, -1} when empty.
std::array<int, 2> labelAnchor(const Mask& mask);

/// \brief `rgb` with each visible part blended in its colour, each full mask's outline
/// drawn, and each label written at the visible part's labelAnchor ("(hidden)" when none).
Image<std::uint8_t> drawOverlay(const Image<std::uint8_t>& rgb, const std::vector<OverlayInstance>& instances);

}  // namespace pilepick
