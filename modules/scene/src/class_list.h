#pragma once
// The `classes` key of a config: "all" (or absent) for the whole catalog, else a list of
// catalog class names.
#include <string>
#include <vector>

#include "pilepick/scene/catalog.h"
#include "yaml_field.h"

namespace pilepick {

inline std::vector<std::string> readClassList(const yaml::Field& root, const Catalog& catalog) {
  std::vector<std::string> out;
  if (!root.has("classes") || (root["classes"].node().IsScalar() && root["classes"].asString() == "all")) {
    for (const auto& k : catalog.classes()) out.push_back(k.name);
    return out;
  }
  const yaml::Field list = root["classes"];
  list.requireSequence();
  if (list.size() == 0) list.fail("no classes");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string name = list[i].asString();
    if (!catalog.find(name)) list[i].fail("unknown class '" + name + "' (known: " + catalog.names() + ")");
    out.push_back(name);
  }
  return out;
}

}  // namespace pilepick
