#pragma once
/// \file
/// \brief Configuration of the Decision-maker Accuracy Tool: how many piles, of what, and
/// which segmenters to compare.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pilepick/core/arrangements.h"
#include "pilepick/core/camera.h"

namespace pilepick {

/// \brief The most piles a run holds, and the highest index of its first pile.
constexpr int kMaxDecisionEvalPiles = 100000;

/// \brief A run of `pilepick eval-decisions`.
struct DecisionEvalConfig {
  std::string name;
  int piles = 100;
  int first_pile = 0;                     ///< the index of the first pile: a long run can go in parts
  int objects = 12;                       ///< per pile
  std::vector<std::string> classes;       ///< drawn from uniformly
  std::uint64_t seed = 0;                 ///< pile i draws everything from (seed, i)
  double hidden_target_share = 0.1;       ///< piles whose target is chosen among fully hidden classes, when there is one
  /// \brief Each pile is seen from the default camera tilted up to this far from straight
  /// down, towards a random side (randomTilt); 0: straight down.
  double camera_max_tilt_deg = 0;
  std::vector<std::string> segmenters{"oracle"};  ///< scored side by side
  std::string model;                      ///< the net's model file (relative paths: to the data folder); empty: perception's (kPerceptionModel)
  DepthNoise noise;                       ///< the camera's depth noise (off unless the config gives `noise`)
  Arrangements arrangements;              ///< objects placed, not dropped
  std::string gripper = "configs/gripper.yaml";  ///< the hand whose grasps are scored (relative paths: to the data folder)
  // Perception's settings for this run: each one unset takes perception's default
  // (PerceiveJob), which is stated there alone.
  std::optional<double> score_threshold;  ///< the lowest detection score kept
  std::optional<double> mask_threshold;   ///< the net's full-mask cut
  std::optional<double> seen_threshold;   ///< a seen head's cut (1: unused)
  int mask_reach_px = 0;                  ///< PerceiveJob::mask_reach
  std::optional<double> wanted_score;     ///< the net's second look for a target it missed
  std::optional<double> second_look_below;  ///< the second look runs when no target scores this
  std::optional<double> on_target_score;    ///< detections on the found target are kept down to this
  /// \brief Learned blocking judges by segmenter (relative paths: to the data folder); a
  /// segmenter without one is judged by the thresholds of BlockingParams.
  std::map<std::string, std::string> blocking_models;
};

/// \brief Reads and validates a config; class names are checked against `known_classes`
/// (Catalog::classNames), `segmenters` lists the names the caller can run.
/// Throws InputError ("file: field: problem").
DecisionEvalConfig loadDecisionEvalConfig(const std::string& path, const std::vector<std::string>& known_classes,
                                          const std::vector<std::string>& segmenters);

}  // namespace pilepick
