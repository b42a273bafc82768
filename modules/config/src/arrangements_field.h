#pragma once
// The `arrangements` key of a config: the shares of a pile's objects placed standing,
// nested, stacked or leaning instead of dropped.
#include "pilepick/config/yaml_field.h"
#include "pilepick/core/arrangements.h"

namespace pilepick {

inline Arrangements readArrangements(const yaml::Field& root) {
  Arrangements a;
  if (!root.has("arrangements")) return a;
  const yaml::Field f = root["arrangements"];
  f.requireMapWith({"upright", "nested", "stacked", "leaning"});
  a.upright = yaml::boundedDouble(f, "upright", 0, 0, 1);
  a.nested = yaml::boundedDouble(f, "nested", 0, 0, 1);
  a.stacked = yaml::boundedDouble(f, "stacked", 0, 0, 1);
  a.leaning = yaml::boundedDouble(f, "leaning", 0, 0, 1);
  if (a.upright + a.nested + a.stacked + a.leaning > 1 + 1e-9) f.fail("the shares add up to more than 1");
  return a;
}

}  // namespace pilepick
