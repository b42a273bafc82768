#pragma once
/// \file
/// \brief The parallel-jaw gripper as boxes: what grasp estimation checks against the
/// occupancy and what planning sweeps along a path (configs/gripper.yaml).
#include <algorithm>
#include <vector>

#include <Eigen/Geometry>

#include "pilepick/core/oriented_box.h"
#include "pilepick/core/tool.h"

namespace pilepick {

/// \brief A suction cup on a short stem between the closed fingers, its lip `reach` in front
/// of the fingertips. It holds where its whole lip lies on a surface flat to `flatness`.
/// With the suction tool the TCP is the centre of the lip, z along the approach (into the
/// surface), and the hand (palm, closed fingers) sits `reach` behind it.
struct SuctionCup {
  double diameter = 0;           ///< lip diameter (m); 0: the hand has no suction cup
  double reach = 0.020;          ///< lip in front of the closed fingertips (m)
  double flatness = 0.0015;      ///< most the surface may leave the lip's plane for a seal (m)
  double max_tilt = 1.0472;      ///< steepest approach from straight down (rad)
  int lip_sectors = 12;          ///< the lip is sealed when every sector of it lies on the surface

  bool present() const { return diameter > 0; }
};

/// \brief A parallel-jaw gripper (reference: about a Franka Hand), in metres.
///
/// Its tool frame (TCP) has the origin midway between the two fingertips, z along the
/// approach (from the palm towards the fingertips: world -z for a top-down grasp), x along
/// the closing axis (the fingers move along +-x) and y along the jaws. The fingers hang
/// from the palm's underside; the palm's underside is `finger_length` behind the TCP.
struct GripperModel {
  double max_opening = 0.080;        ///< widest gap between the finger pads
  double finger_width = 0.020;       ///< finger size along the jaws (TCP y)
  double finger_thickness = 0.010;   ///< finger size along the closing axis (TCP x)
  double finger_length = 0.050;      ///< finger size along the approach (TCP z)
  double palm_width = 0.080;         ///< palm size along the closing axis (TCP x)
  double palm_depth = 0.030;         ///< palm size along the jaws (TCP y)
  double palm_height = 0.030;        ///< palm size along the approach (TCP z)
  double approach_clearance = 0.050; ///< free space needed behind the palm for the straight approach
  /// \brief Steepest lean of the jaws' approach from straight down (rad), tried where no
  /// top-down grasp is free; 0: top-down only.
  double jaws_max_tilt = 0.70;
  /// \brief A sweep is a guarded move: it stops where the pile pushes back harder than this
  /// (N), as a force-limited arm does, instead of crushing objects into the wall.
  double max_push_force = 60.0;
  /// \brief A drag presses the closed fingertips on an object's top with this force (N),
  /// held by the arm's force control while it moves along the line.
  double drag_force = 15.0;
  SuctionCup suction;                ///< the second tool; absent when its diameter is 0

  /// \brief A box of the hand, named for messages.
  struct Part {
    const char* name;
    OrientedBox box;
  };

  /// \brief Where the hand's own frame is for a tool centre point: the tcp for the jaws, `reach`
  /// behind the lip for suction.
  Eigen::Isometry3d handPose(const Eigen::Isometry3d& tcp, Tool tool) const {
    return tool == Tool::Suction ? tcp * Eigen::Translation3d(0, 0, -suction.reach) : tcp;
  }

  /// \brief The boxes the hand fills with `tool` at `tcp`: palm and fingers (`opening` apart;
  /// closed for suction), and for suction the cup and its stem in front of the fingertips.
  std::vector<Part> parts(const Eigen::Isometry3d& tcp, double opening, Tool tool) const {
    const Eigen::Isometry3d hand = handPose(tcp, tool);
    const double jaws = tool == Tool::Suction ? 0.0 : opening;
    std::vector<Part> out{{"palm", palmBox(hand)}, {"+x finger", fingerBox(hand, jaws, +1)}, {"-x finger", fingerBox(hand, jaws, -1)}};
    if (tool == Tool::Suction) out.push_back({"suction cup", cupBox(tcp)});
    return out;
  }

  /// \brief The boxes of parts(), without their names.
  std::vector<OrientedBox> boxes(const Eigen::Isometry3d& tcp, double opening, Tool tool) const {
    std::vector<OrientedBox> out;
    for (const Part& p : parts(tcp, opening, tool)) out.push_back(p.box);
    return out;
  }

  /// \brief The cup and its stem: the lip's square from the lip back to the fingertips.
  OrientedBox cupBox(const Eigen::Isometry3d& tcp) const {
    return box(tcp, {0, 0, -0.5 * suction.reach}, {suction.diameter, suction.diameter, suction.reach});
  }

  /// \brief The finger on the +x side (`side` > 0) or the -x side of the closing axis, with
  /// the pads `opening` apart.
  OrientedBox fingerBox(const Eigen::Isometry3d& tcp, double opening, int side) const {
    const double x = (side > 0 ? 1 : -1) * (0.5 * opening + 0.5 * finger_thickness);
    return box(tcp, {x, 0, -0.5 * finger_length}, {finger_thickness, finger_width, finger_length});
  }

  /// \brief The palm, right behind the fingers.
  OrientedBox palmBox(const Eigen::Isometry3d& tcp) const {
    return box(tcp, {0, 0, -finger_length - 0.5 * palm_height}, {palm_width, palm_depth, palm_height});
  }

  /// \brief The column the gripper comes down through: its whole footprint (palm and open
  /// fingers), from the fingers' root to `approach_clearance` behind the palm. The fingers
  /// pass through it on the way in, so it must be free as well as the final finger boxes.
  OrientedBox approachBox(const Eigen::Isometry3d& tcp, double opening) const {
    const double length = palm_height + approach_clearance;
    return box(tcp, {0, 0, -finger_length - 0.5 * length},
               {footprintWidth(opening), std::max(palm_depth, finger_width), length});
  }

  /// \brief Extent along the closing axis of palm and fingers together.
  double footprintWidth(double opening) const { return std::max(palm_width, opening + 2 * finger_thickness); }

private:
  static OrientedBox box(const Eigen::Isometry3d& tcp, const Eigen::Vector3d& local_center,
                         const Eigen::Vector3d& size) {
    OrientedBox b;
    b.center = tcp * local_center;
    b.size = size;
    b.rotation = Eigen::Quaterniond(tcp.linear()).normalized();
    return b;
  }
};

}  // namespace pilepick
