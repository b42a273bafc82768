#pragma once
// The few ways evidence lines write numbers and segments, shared so they read alike.
#include <cstdio>
#include <string>

#include "pilepick/core/segments.h"

namespace pilepick::text {

// One number through a printf format, e.g. num("%.3f", 0.0254) -> "0.025".
inline std::string num(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// "segment 3 (mug)", or "segment 3" when the class has no name.
inline std::string segment(const Segments& segments, int i) {
  const std::string& c = segments[i].class_name;
  return "segment " + std::to_string(i) + (c.empty() ? "" : " (" + c + ")");
}

}  // namespace pilepick::text
