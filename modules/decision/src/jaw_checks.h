#pragma once
// Internal to the decision module: what a parallel-jaw grasp must clear, the same for a
// top-down grasp and a tilted one: the two fingers, the palm and the column the hand comes
// in through, against the bin and the pile.
#include <string>

#include "pilepick/core/action.h"
#include "pilepick/core/gripper.h"
#include "pilepick/core/occupancy_query.h"
#include "pilepick/decision/bin_geometry.h"

namespace pilepick {

struct GraspParams;

// Opens `c` (at `c.pose`, needing `c.opening`) as wide as the first of `params.extra_openings`
// that leaves every part free, checks it there and measures its clearance. Returns why it
// collides ("kind: details", `c.colliders` filled with who is in the way) or empty when it
// is free. `occupancy` may be null: then only the bin is checked and the clearance is full.
std::string checkJaws(GraspCandidate& c, int index, const OccupancyQuery* occupancy, const GripperModel& gripper,
                      const BinGeometry& bin, const GraspParams& params);

}  // namespace pilepick
