#pragma once
/// \file
/// \brief The gripper's sizes from configs/gripper.yaml, validated.
#include <string>

#include "pilepick/core/gripper.h"

namespace pilepick {

/// \brief Reads a gripper file: `max_opening`, `finger: {width, thickness, length}`,
/// `palm: {width, depth, height}`, `approach_clearance` (metres; a missing key keeps the
/// reference value), `max_push_force` and `drag_force` (N, the latter at most the former) and the optional suction cup, `suction: {diameter,
/// reach, flatness, max_tilt_deg, lip_sectors}` (no cup when absent or its diameter is 0). Throws InputError ("file: field: problem") on unknown keys and on
/// sizes that are not positive (approach_clearance may be 0) or larger than a metre.
GripperModel loadGripperConfig(const std::string& path);

}  // namespace pilepick
