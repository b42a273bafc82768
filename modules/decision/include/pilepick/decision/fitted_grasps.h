#pragma once
/// \file
/// \brief Grasps tried on the fitted shapes before the robot tries them: what the camera
/// saw of an object is not all of it, and a grasp planned on the seen points alone may close
/// on a neighbour's points or land a finger on a hidden part.
#include <vector>

#include "pilepick/core/action.h"
#include "pilepick/core/gripper.h"
#include "pilepick/decision/shape_fit.h"

namespace pilepick {

/// \brief Checks the feasible `candidates` of segment `segment` on the fitted shapes
/// (checkGrasp with every fitted mesh as an object) and moves those that hold there ahead
/// of those that do not, each group in its old order; each checked candidate says what
/// the check found (`on_fitted_shapes`). Nothing changes when the segment has no fit.
/// Throws std::out_of_range when `segment` has no entry in `fits`.
void preferGraspsThatHoldOnFittedShapes(std::vector<GraspCandidate>& candidates, int segment, const ShapeFits& fits,
                                        const GripperModel& gripper);

}  // namespace pilepick
