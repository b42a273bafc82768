#pragma once
/// \file
/// \brief Validated access to a YAML document: every read knows its file and field path,
/// so each problem becomes one InputError line "file: objects[3].class: problem". The
/// readers of configs and of scene and catalog files share it.
#include <array>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

#include "pilepick/core/error.h"

namespace pilepick::yaml {

class Field {
public:
  Field(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  /// Parses a whole file; throws InputError when it is missing or not YAML.
  static Field load(const std::string& file);
  /// Parses a document held in memory, named `file` in errors; throws InputError when it
  /// is empty or not YAML.
  static Field parse(const std::string& text, const std::string& file);

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }

  [[noreturn]] void fail(const std::string& problem) const { throw InputError(file_, path_, problem); }

  /// Requires a map whose keys all appear in `allowed`.
  void requireMapWith(std::initializer_list<const char*> allowed) const;
  void requireSequence() const;
  bool has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull(); }
  Field operator[](const std::string& key) const { return Field(node_[key], file_, child(key)); }
  Field operator[](std::size_t i) const {
    return Field(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
  }
  std::size_t size() const { return node_.size(); }

  double asDouble() const;
  long asInt() const;
  bool asBool() const;
  std::string asString() const;
  /// A string among `known`; else "unknown WHAT 'value' (known: a, b, ...)".
  std::string asOneOf(const std::vector<std::string>& known, const std::string& what) const;
  template <std::size_t N>
  std::array<double, N> asDoubles() const {
    if (!node_.IsSequence() || node_.size() != N) fail("expected a list of " + std::to_string(N) + " numbers");
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = (*this)[i].asDouble();
    return out;
  }

  double getDouble(const std::string& key, double fallback) const { return has(key) ? (*this)[key].asDouble() : fallback; }
  long getInt(const std::string& key, long fallback) const { return has(key) ? (*this)[key].asInt() : fallback; }
  bool getBool(const std::string& key, bool fallback) const { return has(key) ? (*this)[key].asBool() : fallback; }
  std::string getString(const std::string& key, const std::string& fallback) const {
    return has(key) ? (*this)[key].asString() : fallback;
  }
  /// A required key.
  Field require(const std::string& key) const {
    if (!has(key)) Field(YAML::Node(), file_, child(key)).fail("missing");
    return (*this)[key];
  }

private:
  std::string child(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  YAML::Node node_;
  std::string file_;
  std::string path_;
};

/// An integer key within lo..hi, or `fallback` when absent.
inline long boundedInt(const Field& f, const std::string& key, long fallback, long lo, long hi) {
  const long v = f.getInt(key, fallback);
  if (v < lo || v > hi) f[key].fail("must be in " + std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}

/// A bound as people write it: 0.5, 45, 1e-06.
std::string plainNumber(double v);

/// A number key within lo..hi, or `fallback` when absent.
inline double boundedDouble(const Field& f, const std::string& key, double fallback, double lo, double hi) {
  const double v = f.getDouble(key, fallback);
  // A default can fall outside bounds that other keys set (a camera's near plane).
  if (v < lo || v > hi)
    f[key].fail("must be in " + plainNumber(lo) + ".." + plainNumber(hi) + ", got " +
                (f.has(key) ? f[key].node().Scalar() : plainNumber(v) + " (the default)"));
  return v;
}

/// [w, x, y, z], normalised; a zero quaternion fails.
Eigen::Quaterniond readQuaternion(const Field& f);

/// [x, y, z].
Eigen::Vector3d readVector(const Field& f);

/// pose: {position: [x, y, z], quaternion: [w, x, y, z]}; with `allow_look_at` (cameras),
/// look_at (and up) may stand instead of the quaternion.
Eigen::Isometry3d readPose(const Field& f, bool allow_look_at);

/// A number key within lo..hi, or nothing when absent: the default is then whoever uses
/// the value's, not stated again here.
inline std::optional<double> optionalBoundedDouble(const Field& f, const std::string& key, double lo, double hi) {
  if (!f.has(key)) return std::nullopt;
  return boundedDouble(f, key, lo, lo, hi);
}

}  // namespace pilepick::yaml
