#pragma once
// The `classes` key of a config: "all" (or absent) for every known class, else a list of
// known class names.
#include <string>
#include <vector>

#include "pilepick/config/yaml_field.h"

namespace pilepick {

inline std::vector<std::string> readClassList(const yaml::Field& root, const std::vector<std::string>& known) {
  if (!root.has("classes") || (root["classes"].node().IsScalar() && root["classes"].asString() == "all")) return known;
  const yaml::Field list = root["classes"];
  list.requireSequence();
  if (list.size() == 0) list.fail("no classes");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < list.size(); ++i) out.push_back(list[i].asOneOf(known, "class"));
  return out;
}

}  // namespace pilepick
