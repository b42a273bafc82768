// The object of a photo on a plain background: found to the pixel when its edges are
// clear, and flagged for a person when it shares the background's colour.
#include <cmath>

#include <gtest/gtest.h>

#include "pilepick/core/random.h"
#include "pilepick/paste/extract.h"

using namespace pilepick;

namespace {

// A photo of a known shape: a turned box and a disc overlapping it, speckled, on `bg`,
// with the camera's noise on everything.
struct Synthetic {
  Image<std::uint8_t> photo;
  Mask truth;
};

Synthetic syntheticPhoto(std::array<std::uint8_t, 3> bg, std::array<std::uint8_t, 3> object, std::uint64_t seed) {
  const int w = 320, h = 240;
  Synthetic s{Image<std::uint8_t>(w, h, 3), Mask(w, h, 1, 0)};
  Rng rng(seed);
  const double angle = 0.4, c = std::cos(angle), sn = std::sin(angle);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double dx = x + 0.5 - 150, dy = y + 0.5 - 120;
      const double u = c * dx + sn * dy, v = -sn * dx + c * dy;
      const bool box = std::abs(u) < 70 && std::abs(v) < 40;
      const bool disc = std::hypot(x + 0.5 - 215, y + 0.5 - 140) < 38;
      const bool on = box || disc;
      s.truth.at(x, y) = on;
      for (int k = 0; k < 3; ++k) {
        const double speckle = on ? 18 * std::sin(x * 0.7 + k) * std::cos(y * 0.5) : 0;
        const double value = (on ? object[k] : bg[k]) + speckle + rng.uniform(-3, 3);
        s.photo.at(x, y, k) = static_cast<std::uint8_t>(std::clamp(value, 0.0, 255.0));
      }
    }
  return s;
}

double iou(const Mask& a, const Mask& b) {
  std::size_t both = 0, either = 0;
  for (std::size_t p = 0; p < a.data.size(); ++p) {
    both += a.data[p] && b.data[p];
    either += a.data[p] || b.data[p];
  }
  return either ? static_cast<double>(both) / either : 1;
}

}  // namespace

TEST(Extract, AShapeWithClearEdgesIsFoundToWithinAPixel) {
  for (const Backdrop b : {Backdrop::White, Backdrop::Black, Backdrop::Green}) {
    ExtractSettings s;
    s.backdrop = b;
    const Synthetic p = syntheticPhoto(backdropColour(b), {200, 60, 40}, 7);
    const Extraction e = extractObject(p.photo, s);
    std::size_t extra = 0, missed = 0;
    for (std::size_t px = 0; px < e.mask.data.size(); ++px) {
      extra += e.mask.data[px] && !p.truth.data[px];
      missed += !e.mask.data[px] && p.truth.data[px];
    }
    EXPECT_GE(iou(e.mask, p.truth), 0.98) << toString(b) << ": " << extra << " pixels too many, " << missed << " missed";
    EXPECT_EQ(e.doubt, "") << toString(b);
    EXPECT_EQ(e.box, boundingBox(e.mask));
  }
}

TEST(Extract, AnObjectOfTheBackgroundsColourIsFlaggedNotAccepted) {
  const Synthetic white_on_white = syntheticPhoto({255, 255, 255}, {246, 246, 244}, 8);
  const Extraction e = extractObject(white_on_white.photo, ExtractSettings{});
  EXPECT_NE(e.doubt, "") << "IoU " << iou(e.mask, white_on_white.truth);
  // The same photo on black is fine: the colour, not the shape, was the trouble.
  ExtractSettings black;
  black.backdrop = Backdrop::Black;
  const Synthetic on_black = syntheticPhoto({0, 0, 0}, {246, 246, 244}, 8);
  EXPECT_EQ(extractObject(on_black.photo, black).doubt, "");
}

TEST(Extract, APhotoOfNothingGivesAnEmptyMaskAndSaysSo) {
  const Image<std::uint8_t> plain(64, 48, 3, 255);
  const Extraction e = extractObject(plain, ExtractSettings{});
  EXPECT_EQ(countPixels(e.mask), 0u);
  EXPECT_NE(e.doubt.find("no edges"), std::string::npos) << e.doubt;
}
