#pragma once
// Internal to the planning module: one motion through free space with OMPL, the only file
// that includes OMPL. Everything it needs of the world comes in as a validity function.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pilepick/core/planner_settings.h"
#include "pilepick/planning/robot.h"

namespace pilepick::planning_detail {

struct FreeMotion {
  bool found = false;
  bool straight = false;              // the straight line was free: no sampling
  std::vector<Configuration> states;  // from .. to, after simplification
  std::string reason;                 // when not found
  double seconds = 0;                 // the planner's own time
};

using Validity = std::function<bool(const Configuration&)>;

// Plans from `from` to `to` (both valid) with settings.planner, seeded with `seed`: the
// same seed and inputs give the same states whatever else ran in the process before.
FreeMotion planFreeMotion(const Robot& robot, const Validity& valid, const Configuration& from,
                          const Configuration& to, const PlannerSettings& settings, std::uint32_t seed);

// The same problem through ompl::tools::Benchmark: each of `planners`, `runs` times, its
// log (OMPL's format, for ompl_benchmark_statistics and Planner Arena) written to log_file.
void benchmarkFreeMotion(const Robot& robot, const Validity& valid, const Configuration& from, const Configuration& to,
                         const PlannerSettings& settings, const std::vector<std::string>& planners, int runs,
                         const std::string& name, const std::string& log_file);

// True when `name` is a planner planFreeMotion can make.
bool knownPlanner(const std::string& name);
std::vector<std::string> plannerNames();

}  // namespace pilepick::planning_detail
