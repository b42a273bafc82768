#pragma once
/// \file
/// \brief The first robot: the parallel-jaw gripper of configs/gripper.yaml flying freely in
/// SE(3), its configuration the tool pose itself.
#include "pilepick/core/gripper.h"
#include "pilepick/planning/robot.h"

namespace pilepick {

/// \brief A parallel-jaw gripper with no arm: every pose inside the workspace is reachable.
class FreeGripper : public Robot {
public:
  /// \param workspace_min, workspace_max where the tool centre point may go (world, m).
  FreeGripper(const GripperModel& gripper, const Eigen::Vector3d& workspace_min,
              const Eigen::Vector3d& workspace_max);

  Space space() const override { return Space::Pose; }
  std::vector<double> lowerBounds() const override;
  std::vector<double> upperBounds() const override;
  Eigen::Isometry3d toolPose(const Configuration& q) const override;
  std::optional<Configuration> configurationFor(const Eigen::Isometry3d& tool,
                                                const Configuration* near = nullptr) const override;
  /// \brief Palm, the two fingers and, for suction, the cup (GripperModel's boxes).
  std::vector<OrientedBox> collisionBoxes(const Configuration& q, double opening, Tool tool) const override;
  double reach() const override;

  /// \brief The gripper's sizes.
  const GripperModel& gripper() const { return gripper_; }

private:
  GripperModel gripper_;
  Eigen::Vector3d min_, max_;
};

}  // namespace pilepick
