#pragma once
/// \file
/// \brief The zero-padded numbers BOP names its scenes, images and masks by (000042).
#include <cstdio>
#include <string>

namespace pilepick {

/// \brief `i` in six digits, as BOP writes scene, image and object ids.
inline std::string padded6(long i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06ld", i);
  return buf;
}

}  // namespace pilepick
