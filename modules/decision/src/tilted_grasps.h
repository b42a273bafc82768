#pragma once
// Internal to the decision module: jaw grasps that come in at a slant, for an object none of
// whose top-down grasps is free: the object against a wall, or a neighbour standing over one
// side of it.
#include <vector>

#include <Eigen/Core>

#include "pilepick/core/action.h"
#include "pilepick/core/gripper.h"
#include "pilepick/core/occupancy_query.h"
#include "pilepick/core/segments.h"
#include "pilepick/decision/bin_geometry.h"

namespace pilepick {

struct GraspParams;

// Each of `top_down` that fitted the jaws but met the bin or the pile, leaned by each of
// `params.tilts` (shares of the gripper's `jaws_max_tilt`) either way about its finger-width
// axis (the closing axis tilts and the palm leans to one side, so the finger on the other
// side comes in high) and about its closing axis (the fingers stay level, the hand comes in
// from one side), then measured again in its own frame on the segment's seen points and
// checked like any jaw grasp. The fingertips reach as deep past the first point they meet
// as a top-down grasp's, the point between them stays above `support`, and where a finger
// meets a seen surface that surface faces it within `params.tilted_contact_cone`. The best
// `params.tilted_max` feasible ones, best first, then the first as many rejected ones.
std::vector<GraspCandidate> tiltedCandidates(const Segment& segment, int index,
                                             const std::vector<GraspCandidate>& top_down, double support,
                                             const OccupancyQuery* occupancy, const GripperModel& gripper,
                                             const BinGeometry& bin, const GraspParams& params);

}  // namespace pilepick
