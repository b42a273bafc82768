#pragma once
// How the evaluation reports write a rate: "12.3 %".
#include <cstdio>
#include <string>

namespace pilepick {

inline std::string percent(double rate) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100 * rate);
  return buf;
}

}  // namespace pilepick
