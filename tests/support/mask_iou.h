#pragma once
// Intersection over union of two masks of one size; 1 when both are empty.
#include <cstddef>

#include "pilepick/core/mask.h"

namespace pilepick::testing {

inline double maskIou(const Mask& a, const Mask& b) {
  std::size_t inter = 0, uni = 0;
  for (std::size_t p = 0; p < a.data.size(); ++p) {
    inter += a.data[p] && b.data[p];
    uni += a.data[p] || b.data[p];
  }
  return uni ? double(inter) / uni : 1.0;
}

}  // namespace pilepick::testing
