#include "pilepick/fusion/recorded_cloud.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pilepick {

Image<float> cloudFromDepth(const Image<std::uint16_t>& depth, double metres_per_unit, const CameraModel& camera) {
  if (depth.channels != 1) throw std::invalid_argument("cloudFromDepth: the depth image has more than one channel");
  if (depth.width != camera.width || depth.height != camera.height)
    throw std::invalid_argument("cloudFromDepth: the depth image is " + std::to_string(depth.width) + "x" +
                                std::to_string(depth.height) + ", the camera " + std::to_string(camera.width) + "x" +
                                std::to_string(camera.height));
  if (!(metres_per_unit > 0) || !std::isfinite(metres_per_unit))
    throw std::invalid_argument("cloudFromDepth: the depth scale must be positive");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Image<float> cloud(depth.width, depth.height, 3, nan);
  for (int v = 0; v < depth.height; ++v)
    for (int u = 0; u < depth.width; ++u) {
      const std::uint16_t raw = depth.data[static_cast<std::size_t>(v) * depth.width + u];
      if (raw == 0) continue;  // no return
      const double z = raw * metres_per_unit;
      float* p = &cloud.data[3 * (static_cast<std::size_t>(v) * depth.width + u)];
      p[0] = static_cast<float>((u - camera.cx) * z / camera.fx);
      p[1] = static_cast<float>((v - camera.cy) * z / camera.fy);
      p[2] = static_cast<float>(z);
    }
  return cloud;
}

ProjectedCloud projectCloud(const Image<float>& points, const Image<std::uint8_t>& rgb, const CameraModel& camera) {
  if (points.channels != 3) throw std::invalid_argument("projectCloud: points need 3 channels");
  const std::size_t n = points.pixels();
  const bool colour = !rgb.empty();
  if (colour && (rgb.channels != 3 || rgb.pixels() != n)) throw std::invalid_argument("projectCloud: one colour per point");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  ProjectedCloud out;
  out.cloud = Image<float>(camera.width, camera.height, 3, nan);
  if (colour) out.rgb = Image<std::uint8_t>(camera.width, camera.height, 3, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const float* p = &points.data[3 * i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;
    if (p[2] <= 0) {
      ++out.outside;
      continue;
    }
    // Pixel centres at integer coordinates, as cloudFromDepth and the renderer have them.
    const long u = std::lround(camera.fx * p[0] / p[2] + camera.cx), v = std::lround(camera.fy * p[1] / p[2] + camera.cy);
    if (u < 0 || v < 0 || u >= camera.width || v >= camera.height) {
      ++out.outside;
      continue;
    }
    const std::size_t pixel = static_cast<std::size_t>(v) * camera.width + static_cast<std::size_t>(u);
    float* q = &out.cloud.data[3 * pixel];
    if (std::isfinite(q[2])) {
      ++out.hidden;
      // The nearer point is what the camera would see; ties keep the first, for the same bytes.
      if (!(p[2] < q[2])) continue;
    } else {
      ++out.kept;
    }
    q[0] = p[0];
    q[1] = p[1];
    q[2] = p[2];
    if (colour)
      for (int c = 0; c < 3; ++c) out.rgb.data[3 * pixel + c] = rgb.data[3 * i + c];
  }
  return out;
}

Image<std::uint8_t> registerColour(const Image<float>& cloud, const CameraModel& depth_camera,
                                   const Image<std::uint8_t>& rgb, const CameraModel& colour_camera) {
  if (rgb.channels != 3 || rgb.width != colour_camera.width || rgb.height != colour_camera.height)
    throw std::invalid_argument("registerColour: the colour image must be 3 channels of the colour camera's size");
  const Eigen::Isometry3d colour_T_depth = colour_camera.pose.inverse() * depth_camera.pose;
  Image<std::uint8_t> out(cloud.width, cloud.height, 3, 0);
  for (std::size_t i = 0; i < cloud.pixels(); ++i) {
    const Eigen::Vector3d p(cloud.data[3 * i], cloud.data[3 * i + 1], cloud.data[3 * i + 2]);
    if (!p.allFinite()) continue;
    const Eigen::Vector3d q = colour_T_depth * p;
    if (q.z() <= 0) continue;
    const long u = std::lround(colour_camera.fx * q.x() / q.z() + colour_camera.cx);
    const long v = std::lround(colour_camera.fy * q.y() / q.z() + colour_camera.cy);
    if (u < 0 || v < 0 || u >= colour_camera.width || v >= colour_camera.height) continue;
    const std::size_t from = 3 * (static_cast<std::size_t>(v) * colour_camera.width + static_cast<std::size_t>(u));
    for (int c = 0; c < 3; ++c) out.data[3 * i + c] = rgb.data[from + c];
  }
  return out;
}

}  // namespace pilepick
