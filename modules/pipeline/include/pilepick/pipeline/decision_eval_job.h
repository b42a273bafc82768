#pragma once
/// \file
/// \brief `pilepick eval-decisions`: the Decision-maker Accuracy Tool. Simulated piles with
/// a random target each, decided on through the whole perception chain, scored against the
/// simulator's true shapes.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pilepick/evaluate/decision_eval.h"

namespace pilepick {

/// \brief What evaluateDecisions records beside its tallies; each null is not recorded.
struct DecisionEvalRecords {
  std::vector<std::string>* piles = nullptr;   ///< one JSON line per pile and segmenter
  /// \brief Each pile as a scene file: its name (pile_NNN.yaml, NNN the pile's index) and text.
  std::vector<std::pair<std::string, std::string>>* scenes = nullptr;
  /// \brief One CSV row per candidate blocking pair of every frame (blockingCandidates),
  /// under blockingPairsHeader(): the segmenter, the pile, the two segments, the true objects
  /// they stand for, whether the first truly blocks the second, then the pair's features.
  /// What `pilepick train-blocking` learns from.
  std::vector<std::string>* pairs = nullptr;
  /// \brief A folder where each finished pile's records are kept (pile_NNNNN.json) as the
  /// run goes; a pile whose file is there, from a run of the same config, overrides and
  /// records, is read back instead of run again. Empty: none kept.
  std::string partial;
};

/// \brief What a run takes instead of its config's, so that another network or judge is
/// scored on the same piles without a config of its own. Empty: the config's.
struct DecisionEvalOverrides {
  std::string model;  ///< the net's model file
  std::optional<int> first_pile;  ///< so that one config's piles can be run in parts
  std::optional<int> piles;       ///< how many, from first_pile on
  /// \brief Judges by segmenter, over the config's; the file "none" takes the segmenter's
  /// judge away (the thresholds of BlockingParams decide).
  std::map<std::string, std::string> blocking_models;
};

/// \brief The header line of DecisionEvalRecords::pairs.
std::string blockingPairsHeader();

/// \brief Runs a config (configs/eval/*.yaml); one tally per segmenter, in config order.
///
/// Pile i: classes drawn and dropped with seed (config seed, i), the reference top-down
/// camera; the target class is that of a random object, or, for a share of the piles, of a
/// fully hidden one when some class is hidden entirely. Truth, from the true meshes: who
/// blocks whose straight lift (directBlockers). The short-term decision is correct when the
/// object it names next (Decision::next_object, grasp found or not) is one nothing truly
/// blocks (an object interlocked with it aside: withoutInterlocks) and of the target class
/// or truly blocking one, or when it sweeps and no object of
/// the class is visible at all. The picking order is
/// exact when it removes exactly the true blockers of the chosen target, each liftable in
/// its turn, and the target last. Grasps: a top-3 candidate closes on the true object and
/// hits nothing (checkGrasp); a decision that names an object without a grasp on it counts
/// in DecisionTally::no_grasp.
/// `records.piles`, when given, receives one JSON line per pile and segmenter: the target, what
/// the decision named and did, whether that was right, the decision's reason, the true
/// blockers of the target and of the named object, every object's class and true blockers
/// (so other decision rules can be scored on the same piles), each blocking edge with
/// whether the true shapes agree, why the top grasps fail when none holds, the target
/// segment, and the true object each segment stands for (-1: none). `records.scenes`, when given, receives each pile as a scene file
/// (encodeScene). The pile decided is the one its scene file holds, to the last digit, so
/// `pilepick decide` on the file sees what the run saw, and `piles_dir`, when given, the
/// folder of an earlier run's scene files, stands in for the simulation: the same config
/// then gives the same records in a fraction of the time (the drop is most of it), for
/// another model or judge (`overrides`). Throws InputError when a pile's file is missing or unreadable,
/// has another seed, or holds a class the config does not draw for it, and when an
/// override names a segmenter the config does not run. `threads` piles are simulated and decided at once (0: one per core);
/// every record comes out the same whatever their number.
std::vector<std::pair<std::string, DecisionTally>> evaluateDecisions(const std::string& config_path,
                                                                     const std::string& catalog_path, int threads = 0,
                                                                     const DecisionEvalRecords& records = {},
                                                                     const std::string& piles_dir = {},
                                                                     const DecisionEvalOverrides& overrides = {});

}  // namespace pilepick
