#pragma once
/// \file
/// \brief Configuration of `pilepick bench`: the piles the closed loop runs on, and the
/// policies and segmenters compared on the same piles and seeds.
#include <cstdint>
#include <string>
#include <vector>

#include "pilepick/core/arrangements.h"
#include "pilepick/core/camera.h"

namespace pilepick {

/// \brief The most piles a bench holds.
constexpr int kMaxBenchPiles = 100000;

/// \brief A run of `pilepick bench`.
struct BenchConfig {
  std::string name;
  int piles = 200;
  int objects = 12;                       ///< per pile
  std::vector<std::string> classes;       ///< drawn from uniformly
  std::uint64_t seed = 0;                 ///< pile i draws everything from (seed, i)
  double hidden_target_share = 0.1;       ///< piles whose target starts fully hidden, when one can
  int step_limit = 10;                    ///< actions per episode at most
  std::vector<std::string> policies{"pilepick"};
  std::vector<std::string> segmenters{"oracle"};
  DepthNoise noise;                       ///< the camera's depth noise (off unless the config gives `noise`)
  Arrangements arrangements;              ///< objects placed, not dropped
};

/// \brief Reads and validates a config: classes against `known_classes`, policies against
/// `known_policies`, segmenters against `known_segmenters`. Throws InputError(file, key,
/// problem) on anything else.
BenchConfig loadBenchConfig(const std::string& path, const std::vector<std::string>& known_classes,
                            const std::vector<std::string>& known_policies,
                            const std::vector<std::string>& known_segmenters);

}  // namespace pilepick
