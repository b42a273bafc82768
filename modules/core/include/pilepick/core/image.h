#pragma once
/// \file
/// \brief A plain row-major image: the one pixel container shared by every stage.
#include <cstddef>
#include <vector>

namespace pilepick {

/// \brief Row-major, interleaved-channel image. Pixel (u, v) of channel c is
/// `data[(v * width + u) * channels + c]`, the layout of an organized cloud.
template <typename T>
struct Image {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<T> data;

  Image() = default;
  /// \brief An image filled with `fill`.
  Image(int w, int h, int c = 1, T fill = T{})
      : width(w), height(h), channels(c), data(static_cast<std::size_t>(w) * h * c, fill) {}

  /// \brief Number of pixels (not values).
  std::size_t pixels() const { return static_cast<std::size_t>(width) * height; }
  bool empty() const { return data.empty(); }
  T& at(int u, int v, int c = 0) { return data[(static_cast<std::size_t>(v) * width + u) * channels + c]; }
  const T& at(int u, int v, int c = 0) const {
    return data[(static_cast<std::size_t>(v) * width + u) * channels + c];
  }
};

}  // namespace pilepick
