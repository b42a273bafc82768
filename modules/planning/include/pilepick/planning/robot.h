#pragma once
/// \file
/// \brief What the planner needs of a robot: the space it moves in, where its tool is, and
/// the boxes it fills. A free-flying gripper is the first robot; an arm (URDF + inverse
/// kinematics) implements the same interface, and no caller changes.
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "pilepick/core/oriented_box.h"
#include "pilepick/core/tool.h"

namespace pilepick {

/// \brief A robot's coordinates: the tool pose for a free-flying tool, joint values for an arm.
using Configuration = std::vector<double>;

/// \brief A robot as the motion planner sees it.
class Robot {
public:
  /// \brief The kinds of configuration space the planner searches.
  enum class Space {
    Pose,   ///< SE(3): (x, y, z, qw, qx, qy, qz), the tool pose itself
    Joints  ///< R^n: one value per joint, within lowerBounds()..upperBounds()
  };

  virtual ~Robot() = default;

  /// \brief The kind of space the configurations live in.
  virtual Space space() const = 0;

  /// \brief Pose: the bounds of the tool position (3 values); Joints: the joint limits.
  virtual std::vector<double> lowerBounds() const = 0;
  /// \brief See lowerBounds().
  virtual std::vector<double> upperBounds() const = 0;

  /// \brief World pose of the tool centre point at `q` (forward kinematics).
  virtual Eigen::Isometry3d toolPose(const Configuration& q) const = 0;

  /// \brief A configuration that puts the tool at `tool` (inverse kinematics), nearest
  /// `near` when given; empty when the pose cannot be reached.
  virtual std::optional<Configuration> configurationFor(const Eigen::Isometry3d& tool,
                                                        const Configuration* near = nullptr) const = 0;

  /// \brief The boxes the robot fills at `q` holding `tool` ready, its jaws `opening` apart
  /// (world frame).
  virtual std::vector<OrientedBox> collisionBoxes(const Configuration& q, double opening, Tool tool) const = 0;

  /// \brief The farthest any point of the robot lies from the tool centre point (m): how far
  /// a turn of one radian moves it, which sets how finely rotations are checked.
  virtual double reach() const = 0;
};

}  // namespace pilepick
