#pragma once
/// \file
/// \brief How `paste extract` finds an object in a photo (configs/paste/extract.yaml).
#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace pilepick {

/// \brief The plain background the photos were taken on; the object must not share it.
enum class Backdrop { White, Black, Green };

inline std::optional<Backdrop> backdropNamed(const std::string& name) {
  if (name == "white") return Backdrop::White;
  if (name == "black") return Backdrop::Black;
  if (name == "green") return Backdrop::Green;
  return std::nullopt;
}

inline const char* toString(Backdrop b) { return b == Backdrop::White ? "white" : b == Backdrop::Black ? "black" : "green"; }

/// \brief Its colour in RGB; green is chroma-key green.
inline std::array<std::uint8_t, 3> backdropColour(Backdrop b) {
  if (b == Backdrop::White) return {255, 255, 255};
  if (b == Backdrop::Black) return {0, 0, 0};
  return {0, 177, 64};
}

struct ExtractSettings {
  Backdrop backdrop = Backdrop::White;
  double blur_sigma = 1.5;            ///< Gaussian blur before Canny, pixels
  double canny_low = 30, canny_high = 90;
  int close_px = 3;                   ///< edges are dilated this much to close gaps, and the fill eroded back
  double min_area = 0.01;             ///< of the photo: a smaller mask is doubtful
  double max_area = 0.9;              ///< of the photo: a larger one is too
  double min_solidity = 0.75;         ///< mask area over its convex hull's: below, the edges did not close
  double colour_tolerance = 40;       ///< RGB distance within which a pixel has the background's colour
  double shared_colour_share = 0.25;  ///< this share of the mask in the background's colour: doubtful
};

}  // namespace pilepick
