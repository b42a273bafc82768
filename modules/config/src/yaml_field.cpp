#include "pilepick/config/yaml_field.h"

#include <algorithm>
#include <cstdio>
#include <set>

#include "pilepick/core/camera.h"
#include "pilepick/core/read_file.h"

namespace pilepick::yaml {

Field Field::load(const std::string& file) { return parse(readWholeFile(file), file); }

std::string plainNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

namespace {

// yaml-cpp keeps one of two equal keys silently; a file that says a thing twice is wrong.
void refuseDuplicateKeys(const YAML::Node& node, const std::string& file, const std::string& path) {
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
      const std::string where = path.empty() ? key : path + "." + key;
      if (!seen.insert(key).second) throw InputError(file, where, "given twice");
      refuseDuplicateKeys(kv.second, file, where);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) refuseDuplicateKeys(node[i], file, path + "[" + std::to_string(i) + "]");
  }
}

}  // namespace

Field Field::parse(const std::string& text, const std::string& file) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsDefined() || root.IsNull()) throw InputError(file, "", "empty document");
    refuseDuplicateKeys(root, file, "");
    return Field(root, file, "");
  } catch (const YAML::Exception& e) {
    throw InputError(file, "line " + std::to_string(e.mark.line + 1), "not valid YAML (" + e.msg + ")");
  }
}

void Field::requireMapWith(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) fail("expected a map");
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) fail("a key must be a plain name, not a list or a map");
    const std::string key = kv.first.Scalar();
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

Eigen::Quaterniond readQuaternion(const yaml::Field& f) {
  const auto q = f.asDoubles<4>();
  const Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
  if (quat.norm() < 1e-9) f.fail("rotation cannot be normalised (zero quaternion)");
  return quat.normalized();
}

Eigen::Vector3d readVector(const yaml::Field& f) {
  const auto v = f.asDoubles<3>();
  return {v[0], v[1], v[2]};
}

// pose: {position: [x, y, z], quaternion: [w, x, y, z]}; the camera may give
// look_at (and up) instead of a quaternion.
Eigen::Isometry3d readPose(const yaml::Field& f, bool allow_look_at) {
  if (allow_look_at)
    f.requireMapWith({"position", "quaternion", "look_at", "up"});
  else
    f.requireMapWith({"position", "quaternion"});
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (f.has("position")) pose.translation() = readVector(f["position"]);
  if (f.has("look_at")) {
    if (f.has("quaternion")) f["look_at"].fail("give either quaternion or look_at, not both");
    const Eigen::Vector3d up = f.has("up") ? readVector(f["up"]) : Eigen::Vector3d::UnitY();
    try {
      pose = lookAt(pose.translation(), readVector(f["look_at"]), up);
    } catch (const std::invalid_argument& e) {
      f["look_at"].fail(e.what());
    }
  } else if (f.has("quaternion")) {
    pose.linear() = readQuaternion(f["quaternion"]).toRotationMatrix();
  }
  return pose;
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
