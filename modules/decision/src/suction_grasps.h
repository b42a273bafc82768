#pragma once
// Suction grasps for one segment from its seen points: where a patch of the surface as
// wide as the cup is flat enough to seal, the cup comes in along the patch's normal.
#include <vector>

#include "pilepick/core/action.h"
#include "pilepick/core/gripper.h"
#include "pilepick/core/occupancy_query.h"
#include "pilepick/core/segments.h"
#include "pilepick/decision/bin_geometry.h"

namespace pilepick {

struct GraspParams;

// The suction candidates of `segment` (index `index`): at most `suction_max` feasible ones,
// best first and at least a cup's radius apart, then the rejected ones. Empty when the
// gripper has no cup. `occupancy` may be null (no pile to collide with).
std::vector<GraspCandidate> suctionCandidates(const Segment& segment, int index, const OccupancyQuery* occupancy,
                                              const GripperModel& gripper, const BinGeometry& bin,
                                              const GraspParams& params);

}  // namespace pilepick
