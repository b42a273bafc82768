#pragma once
/// \file
/// \brief Reading a plan.json that `pilepick plan` wrote back into a path, the gripper it
/// was planned for and what it was planned on, so that it can be drawn over any view.
#include <cstddef>
#include <optional>
#include <string>

#include "pilepick/core/gripper.h"
#include "pilepick/core/path.h"

namespace pilepick {

/// \brief What a plan file holds.
struct PlanFile {
  Path path;
  std::string class_name;        ///< of the segment acted on; empty when none
  GripperModel gripper;          ///< the file's, or the default one when it has none
  std::optional<double> resolution;              ///< voxel edge of the map planned on (m)
  std::optional<std::size_t> occupied_voxels;    ///< occupied voxels of that map
};

/// \brief Reads `file`. Throws InputError(file, field, problem) when it is missing, not
/// JSON, or a field is missing, of the wrong type or not finite.
PlanFile readPlanFile(const std::string& file);

}  // namespace pilepick
