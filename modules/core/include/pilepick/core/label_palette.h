#pragma once
/// \file
/// \brief The colours of segment labels, one palette for every picture of a perception:
/// the OctoMap (.ot) perceive writes and the views drawn of it agree on them.
#include <array>
#include <cstdint>

namespace pilepick {

/// \brief Trubetskoy's 12 distinct colours; segment s gets colour s mod 12 (red, blue,
/// green, orange, purple, cyan, yellow, pink, brown, lime, navy, teal).
inline constexpr std::uint8_t kLabelPalette[12][3] = {
    {230, 25, 75},  {0, 130, 200},  {60, 180, 75},  {245, 130, 48}, {145, 30, 180}, {70, 240, 240},
    {255, 225, 25}, {240, 50, 230}, {170, 110, 40}, {210, 245, 60}, {0, 0, 128},    {0, 128, 128}};

/// \brief Grey, for occupied space no segment owns (the bin, the table).
inline constexpr std::uint8_t kUnlabelledColour[3] = {128, 128, 128};

/// \brief The colour of segment `segment`; grey for a negative one.
inline std::array<std::uint8_t, 3> labelColour(int segment) {
  const std::uint8_t* c = segment < 0 ? kUnlabelledColour : kLabelPalette[segment % 12];
  return {c[0], c[1], c[2]};
}

/// \brief The palette index of `colour`, or -1 when it is not a label colour.
inline int paletteIndex(const std::array<std::uint8_t, 3>& colour) {
  for (int i = 0; i < 12; ++i)
    if (colour[0] == kLabelPalette[i][0] && colour[1] == kLabelPalette[i][1] && colour[2] == kLabelPalette[i][2])
      return i;
  return -1;
}

}  // namespace pilepick
