#include "pilepick/config/yaml_field.h"

#include <algorithm>

#include "pilepick/core/read_file.h"

namespace pilepick::yaml {

Field Field::load(const std::string& file) { return parse(readWholeFile(file), file); }

Field Field::parse(const std::string& text, const std::string& file) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsDefined() || root.IsNull()) throw InputError(file, "", "empty document");
    return Field(root, file, "");
  } catch (const YAML::Exception& e) {
    throw InputError(file, "line " + std::to_string(e.mark.line + 1), "not valid YAML (" + e.msg + ")");
  }
}

void Field::requireMapWith(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) fail("expected a map");
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    const bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; });
    if (!known) Field(kv.second, file_, child(key)).fail("unknown key");
  }
}

void Field::requireSequence() const {
  if (!node_.IsSequence()) fail("expected a list");
}

double Field::asDouble() const {
  if (!node_.IsScalar()) fail("expected a number");
  double v = 0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("expected a number, got '" + node_.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail("not a finite number");
  return v;
}

long Field::asInt() const {
  if (!node_.IsScalar()) fail("expected an integer");
  try {
    return node_.as<long>();
  } catch (const YAML::Exception&) {
    fail("expected an integer, got '" + node_.Scalar() + "'");
  }
}

bool Field::asBool() const {
  if (!node_.IsScalar()) fail("expected true or false");
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    fail("expected true or false, got '" + node_.Scalar() + "'");
  }
}

std::string Field::asString() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

std::string Field::asOneOf(const std::vector<std::string>& known, const std::string& what) const {
  const std::string value = asString();
  if (std::find(known.begin(), known.end(), value) == known.end()) {
    std::string names;
    for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
    fail("unknown " + what + " '" + value + "' (known: " + names + ")");
  }
  return value;
}

}  // namespace pilepick::yaml
