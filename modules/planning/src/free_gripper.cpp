#include "pilepick/planning/free_gripper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pilepick {

FreeGripper::FreeGripper(const GripperModel& gripper, const Eigen::Vector3d& workspace_min,
                         const Eigen::Vector3d& workspace_max)
    : gripper_(gripper), min_(workspace_min), max_(workspace_max) {
  if (!min_.allFinite() || !max_.allFinite() || (max_ - min_).minCoeff() <= 0)
    throw std::invalid_argument("FreeGripper: the workspace must be a finite box with positive size");
}

std::vector<double> FreeGripper::lowerBounds() const { return {min_.x(), min_.y(), min_.z()}; }
std::vector<double> FreeGripper::upperBounds() const { return {max_.x(), max_.y(), max_.z()}; }

Eigen::Isometry3d FreeGripper::toolPose(const Configuration& q) const {
  if (q.size() != 7) throw std::invalid_argument("FreeGripper: a configuration has 7 values");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(q[0], q[1], q[2]);
  pose.linear() = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  return pose;
}

std::optional<Configuration> FreeGripper::configurationFor(const Eigen::Isometry3d& tool, const Configuration*) const {
  const Eigen::Vector3d p = tool.translation();
  if (!p.allFinite() || (p - min_).minCoeff() < -1e-9 || (max_ - p).minCoeff() < -1e-9) return std::nullopt;
  Eigen::Quaterniond r(tool.linear());
  r.normalize();
  if (r.w() < 0) r.coeffs() = -r.coeffs();  // one of the two equal quaternions, so bytes repeat
  return Configuration{p.x(), p.y(), p.z(), r.w(), r.x(), r.y(), r.z()};
}

std::vector<OrientedBox> FreeGripper::collisionBoxes(const Configuration& q, double opening, Tool tool) const {
  return gripper_.boxes(toolPose(q), opening, tool);
}

double FreeGripper::reach() const {
  const GripperModel& g = gripper_;
  const double half_x = 0.5 * g.footprintWidth(g.max_opening);
  const double half_y = 0.5 * std::max(g.palm_depth, g.finger_width);
  const double cup = g.suction.present() ? g.suction.reach : 0.0;
  return std::sqrt(half_x * half_x + half_y * half_y + std::pow(g.finger_length + g.palm_height + cup, 2));
}

}  // namespace pilepick
