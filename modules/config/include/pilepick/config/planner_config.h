#pragma once
/// \file
/// \brief The motion planner's settings from configs/planner.yaml, validated.
#include <string>
#include <vector>

#include "pilepick/core/planner_settings.h"

namespace pilepick {

/// \brief Reads a planner file (keys as PlannerSettings names them; `speeds: {linear,
/// angular, contact}`; `home` and `drop_off` as poses {position, quaternion [w, x, y, z]};
/// a missing key keeps the default). Throws InputError ("file: field: problem") on unknown
/// keys, a planner not in `known_planners` (when given), and times, paddings, resolutions
/// or speeds that are negative, zero where they must not be, or absurdly large.
PlannerSettings loadPlannerConfig(const std::string& path, const std::vector<std::string>& known_planners = {});

/// \brief The `benchmark_planners` list of a planner file (OMPL's benchmark compares them);
/// the file's planner alone when absent.
std::vector<std::string> benchmarkPlanners(const std::string& path);

}  // namespace pilepick
