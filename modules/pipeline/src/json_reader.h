#pragma once
// Internal to the pipeline: reading the JSON files it writes, with errors that name the
// file and the field.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "pilepick/core/camera.h"
#include "pilepick/core/error.h"
#include "pilepick/core/mask.h"
#include "pilepick/core/oriented_box.h"
#include "pilepick/core/rle.h"

namespace pilepick::json_reader {

using nlohmann::json;

inline json readJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "", "cannot be read");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(path.string(), "", std::string("not valid JSON: ") + e.what());
  }
}

/// Field access that names the file and the field when it goes wrong.
struct Reader {
  std::string file;
  const json& at(const json& j, const std::string& key, const std::string& where) const {
    if (!j.is_object() || !j.contains(key)) throw InputError(file, where + key, "missing");
    return j[key];
  }
  double number(const json& j, const std::string& key, const std::string& where) const {
    const json& v = at(j, key, where);
    if (!v.is_number()) throw InputError(file, where + key, "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw InputError(file, where + key, "must be finite");
    return d;
  }
  Eigen::Vector3d vec3(const json& j, const std::string& key, const std::string& where) const {
    const json& v = at(j, key, where);
    if (!v.is_array() || v.size() != 3) throw InputError(file, where + key, "must be [x, y, z]");
    Eigen::Vector3d out;
    for (int k = 0; k < 3; ++k) {
      if (!v[k].is_number()) throw InputError(file, where + key, "must hold numbers");
      out[k] = v[k].get<double>();
    }
    return out;
  }
  Eigen::Isometry3d pose(const json& j, const std::string& key, const std::string& where) const {
    const json& v = at(j, key, where);
    if (!v.is_array() || v.size() != 16) throw InputError(file, where + key, "must be a row-major 4x4 matrix");
    Eigen::Matrix4d m;
    for (int k = 0; k < 16; ++k) m(k / 4, k % 4) = v[k].get<double>();
    Eigen::Isometry3d out;
    out.matrix() = m;
    return out;
  }
  OrientedBox box(const json& j, const std::string& key, const std::string& where) const {
    const json& b = at(j, key, where);
    OrientedBox out;
    out.center = vec3(b, "center", where + key + ".");
    out.size = vec3(b, "size", where + key + ".");
    const json& q = at(b, "quaternion", where + key + ".");
    if (!q.is_array() || q.size() != 4) throw InputError(file, where + key + ".quaternion", "must be [w, x, y, z]");
    out.rotation = Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>()).normalized();
    return out;
  }
  Mask mask(const json& j, const std::string& key, const std::string& where, const CameraModel& camera) const {
    const json& m = at(j, key, where);
    const json& size = at(m, "size", where + key + ".");
    const json& counts = at(m, "counts", where + key + ".");
    if (!size.is_array() || size.size() != 2 || !counts.is_string()) throw InputError(file, where + key, "not an RLE");
    Rle rle;
    rle.height = size[0].get<int>();
    rle.width = size[1].get<int>();
    if (rle.width != camera.width || rle.height != camera.height)
      throw InputError(file, where + key + ".size",
                       std::to_string(rle.width) + "x" + std::to_string(rle.height) + ", the camera " +
                           std::to_string(camera.width) + "x" + std::to_string(camera.height));
    try {
      rle.counts = rleCountsFromString(counts.get<std::string>());
      return decodeRle(rle);
    } catch (const std::exception& e) {
      throw InputError(file, where + key + ".counts", e.what());
    }
  }
};

}  // namespace pilepick::json_reader
