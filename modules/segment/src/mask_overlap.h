#pragma once
#include <algorithm>
#include <cstddef>

#include "pilepick/core/instances.h"

namespace pilepick {

/// Pixels two instances' full masks share, counted over the overlap of their boxes only.
inline std::size_t fullMaskOverlap(const Instance& a, const Instance& b) {
  const int x0 = std::max(a.box.x, b.box.x), x1 = std::min(a.box.x + a.box.width, b.box.x + b.box.width);
  const int y0 = std::max(a.box.y, b.box.y), y1 = std::min(a.box.y + a.box.height, b.box.y + b.box.height);
  std::size_t inter = 0;
  for (int v = y0; v < y1; ++v)
    for (int u = x0; u < x1; ++u) inter += a.full.at(u, v) && b.full.at(u, v);
  return inter;
}

}  // namespace pilepick
