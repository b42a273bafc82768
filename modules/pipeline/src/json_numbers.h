#pragma once
// How the pipeline's JSON files write numbers and geometry: rounded to a micrometre (more
// digits only make diffs noisy), NaN and infinity as null, poses as row-major 4x4 matrices
// or as position + quaternion [w, x, y, z].
#include <cmath>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace pilepick::json_numbers {

inline nlohmann::json number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return std::round(v * 1e6) / 1e6 + 0.0;  // + 0.0: no "-0"
}

inline nlohmann::json vec(const Eigen::Vector3d& v) { return {number(v.x()), number(v.y()), number(v.z())}; }

inline nlohmann::json quaternion(const Eigen::Quaterniond& q) { return {number(q.w()), number(q.x()), number(q.y()), number(q.z())}; }

inline nlohmann::json matrix(const Eigen::Isometry3d& pose) {
  nlohmann::json m = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) m.push_back(number(pose.matrix()(r, k)));
  return m;
}

inline nlohmann::json positionQuaternion(const Eigen::Isometry3d& pose) {
  return {{"position", vec(pose.translation())}, {"quaternion", quaternion(Eigen::Quaterniond(pose.linear()).normalized())}};
}

}  // namespace pilepick::json_numbers
