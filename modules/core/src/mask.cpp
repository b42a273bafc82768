#include "pilepick/core/mask.h"

#include <algorithm>
#include <stdexcept>

namespace pilepick {

std::size_t countPixels(const Mask& m) {
  return static_cast<std::size_t>(std::count_if(m.data.begin(), m.data.end(), [](std::uint8_t v) { return v != 0; }));
}

PixelBox boundingBox(const Mask& m) {
  int x0 = m.width, y0 = m.height, x1 = -1, y1 = -1;
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u)
      if (m.at(u, v)) {
        x0 = std::min(x0, u);
        x1 = std::max(x1, u);
        y0 = std::min(y0, v);
        y1 = std::max(y1, v);
      }
  if (x1 < 0) return {};
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

bool isSubset(const Mask& inner, const Mask& outer) {
  if (inner.width != outer.width || inner.height != outer.height)
    throw std::invalid_argument("isSubset: masks differ in size");
  for (std::size_t i = 0; i < inner.data.size(); ++i)
    if (inner.data[i] && !outer.data[i]) return false;
  return true;
}

Image<std::uint8_t> maskTo255(const Mask& m) {
  Image<std::uint8_t> out = m;
  for (auto& v : out.data) v = v ? 255 : 0;
  return out;
}

Mask maskOfLabel(const Image<std::uint16_t>& labels, std::uint16_t label) {
  Mask m(labels.width, labels.height);
  for (std::size_t i = 0; i < labels.data.size(); ++i) m.data[i] = labels.data[i] == label;
  return m;
}

}  // namespace pilepick
