#pragma once
/// \file
/// \brief Resizing images: area-averaged colour, nearest-neighbour depth and masks (an
/// average of depth across an object's edge would invent a surface in mid-air).
#include <cmath>
#include <cstdint>

#include "pilepick/core/image.h"

namespace pilepick {

inline Image<std::uint8_t> resizeRgb(const Image<std::uint8_t>& in, int w, int h) {
  if (in.width == w && in.height == h) return in;
  Image<std::uint8_t> out(w, h, in.channels);
  const double sx = static_cast<double>(in.width) / w, sy = static_cast<double>(in.height) / h;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const int x0 = static_cast<int>(u * sx), x1 = std::max(x0 + 1, static_cast<int>((u + 1) * sx));
      const int y0 = static_cast<int>(v * sy), y1 = std::max(y0 + 1, static_cast<int>((v + 1) * sy));
      for (int c = 0; c < in.channels; ++c) {
        int sum = 0, n = 0;
        for (int y = y0; y < y1 && y < in.height; ++y)
          for (int x = x0; x < x1 && x < in.width; ++x, ++n) sum += in.at(x, y, c);
        out.at(u, v, c) = static_cast<std::uint8_t>(n ? (sum + n / 2) / n : 0);
      }
    }
  return out;
}

inline Image<float> resizeDepth(const Image<float>& in, int w, int h) {
  if (in.width == w && in.height == h) return in;
  Image<float> out(w, h, 1);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      out.at(u, v) = in.at(std::min(in.width - 1, static_cast<int>((u + 0.5) * in.width / w)),
                           std::min(in.height - 1, static_cast<int>((v + 0.5) * in.height / h)));
  return out;
}

/// Nearest-neighbour resize of a mask (sampled at pixel centres).
inline Image<std::uint8_t> resizeMask(const Image<std::uint8_t>& in, int w, int h) {
  if (in.width == w && in.height == h) return in;
  Image<std::uint8_t> out(w, h, 1);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      out.at(u, v) = in.at(std::min(in.width - 1, static_cast<int>((u + 0.5) * in.width / w)),
                           std::min(in.height - 1, static_cast<int>((v + 0.5) * in.height / h)));
  return out;
}

}  // namespace pilepick
