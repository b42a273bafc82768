#include "pilepick/core/camera.h"

#include <cmath>
#include <stdexcept>

namespace pilepick {

CameraModel atImageSize(const CameraModel& camera, int width, int height) {
  CameraModel c = camera;
  c.fx = c.fy = camera.fx * width / camera.width;
  c.cx = width / 2.0;
  c.cy = height / 2.0;
  c.width = width;
  c.height = height;
  return c;
}

Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up) {
  Eigen::Vector3d z = target - eye;
  if (z.norm() < 1e-12) throw std::invalid_argument("lookAt: eye equals target");
  z.normalize();
  // Image up is -y, so x = (-up) x z; it vanishes when up is parallel to the view.
  Eigen::Vector3d x = (-up).cross(z);
  if (x.norm() < 1e-9) throw std::invalid_argument("lookAt: up is parallel to the viewing direction");
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = y;
  pose.linear().col(2) = z;
  pose.translation() = eye;
  return pose;
}

std::optional<Eigen::Vector2i> pixelOf(const CameraModel& camera, const Eigen::Vector3d& world) {
  const Eigen::Vector3d c = camera.pose.inverse() * world;
  if (c.z() <= 1e-6) return std::nullopt;
  return Eigen::Vector2i(static_cast<int>(std::lround(camera.fx * c.x() / c.z() + camera.cx)),
                         static_cast<int>(std::lround(camera.fy * c.y() / c.z() + camera.cy)));
}

}  // namespace pilepick
