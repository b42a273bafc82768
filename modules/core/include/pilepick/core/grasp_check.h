#pragma once
/// \file
/// \brief Whether a grasp (jaws or suction cup) holds on an object's shape and hits nothing else:
/// the simulator's truth scores grasps with it on the true meshes, the decision-maker on
/// the fitted ones.
#include <string>
#include <vector>

#include "pilepick/core/action.h"
#include "pilepick/core/gripper.h"
#include "pilepick/core/mesh.h"

namespace pilepick {

/// \brief The verdict on one grasp against a set of shapes.
struct GraspCheck {
  bool closes = false;        ///< the object lies between the jaws and fits the opening; suction: the lip seals
  bool collides = false;      ///< a finger (at the opening) or the palm hits something
  std::string reason;         ///< "kind: details" for each failure, "; "-joined; empty when valid
  int colliding_object = -1;  ///< object index hit (may be the grasped one), -2 an obstacle, -1 none
  int points_between = 0;     ///< surface samples of the grasped object inside the closing region (suction: under the lip)
  double extent = 0;          ///< the object's width along the closing axis where the jaws sweep (m)

  /// \brief The grasp would hold: it closes on the object and hits nothing.
  bool valid() const { return closes && !collides; }
};

/// \brief Checks grasp `g` on object `object` of `objects` (world meshes) with `obstacles`
/// (bin walls, floor; world meshes) in the way. The closing region is the box between
/// the finger pads: `g.opening` wide along the tool x, `finger_width` along y, from the
/// fingertips back `finger_length` along z. It closes when the object's surface reaches
/// into that region and the object's width along x, over the region and the two finger
/// boxes, is below the opening (and the opening within the gripper's range). It collides
/// when a surface sample of any mesh (the grasped object included) lies in either finger
/// box at the opening or in the palm box, or when a finger or the palm lies wholly inside
/// an object. Meshes are sampled about `spacing` apart, only near the gripper.
///
/// A suction grasp (`g.tool`) seals when every one of the cup's `lip_sectors` finds the
/// object's surface under the lip (the outer fifth of its radius) within `flatness` of the
/// first contact, met within half the cup's reach of the planned lip along its axis; it
/// collides when, at that contact, another mesh meets the palm, the closed fingers or the
/// cup, or the grasped object fills the cup or meets the hand.
/// Throws std::out_of_range when `object` is not an index of `objects`, and
/// std::invalid_argument when `spacing` <= 0.
GraspCheck checkGrasp(const GraspCandidate& g, const GripperModel& gripper, int object,
                      const std::vector<TriangleMesh>& objects, const std::vector<TriangleMesh>& obstacles,
                      double spacing = 0.0025);

}  // namespace pilepick
