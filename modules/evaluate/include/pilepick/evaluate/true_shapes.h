#pragma once
/// \file
/// \brief Ground truth from the simulator's true shapes (world-frame meshes), for scoring
/// the decision-maker: which objects block which from being lifted straight up, and
/// whether a grasp really closes on its object without hitting anything.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "pilepick/core/action.h"
#include "pilepick/core/gripper.h"
#include "pilepick/core/mesh.h"
#include "pilepick/core/mesh_sampling.h"
#include "pilepick/core/mesh_stacking.h"

namespace pilepick {

/// \brief Everything that must go before `target` can be lifted: the transitive closure
/// of `direct` from `target`, sorted, without `target` itself (even within a cycle).
/// Throws std::out_of_range for a target or blocker index outside `direct`.
std::vector<int> allBlockers(const std::vector<std::vector<int>>& direct, int target);

/// \brief `direct` with every mutual pair dropped (i blocks j and j blocks i): interlocked
/// objects cannot be lifted one before the other, so taking either first is the only
/// possible move and neither may count as blocked by the other. Longer cycles stay.
/// Throws std::out_of_range for a blocker index outside `direct`.
std::vector<std::vector<int>> withoutInterlocks(const std::vector<std::vector<int>>& direct);

/// \brief True when every direct blocker of object `i` is removed. `removed[j]` != 0 marks
/// j as removed; indices beyond `removed` count as not removed. Throws std::out_of_range
/// when `i` is outside `direct`.
bool liftable(int i, const std::vector<std::vector<int>>& direct, const std::vector<char>& removed);

/// \brief The verdict on one grasp against the true shapes.
struct GraspCheck {
  bool closes = false;        ///< the grasped object lies between the jaws and fits the opening
  bool collides = false;      ///< a finger (at the opening) or the palm hits something
  std::string reason;         ///< "kind: details" for each failure, "; "-joined; empty when valid
  int colliding_object = -1;  ///< object index hit (may be the grasped one), -2 an obstacle, -1 none
  int points_between = 0;     ///< surface samples of the grasped object inside the closing region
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
/// Throws std::out_of_range when `object` is not an index of `objects`, and
/// std::invalid_argument when `spacing` <= 0.
GraspCheck checkGrasp(const GraspCandidate& g, const GripperModel& gripper, int object,
                      const std::vector<TriangleMesh>& objects, const std::vector<TriangleMesh>& obstacles,
                      double spacing = 0.0025);

}  // namespace pilepick
