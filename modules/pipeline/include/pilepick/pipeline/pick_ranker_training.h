#pragma once
/// \file
/// \brief `pilepick train-picks`: a pick ranker for a blocking judge, from the candidate picks
/// of `eval-decisions` records decided with judges that had not seen those piles.
#include <string>
#include <vector>

#include "pilepick/decision/blocking_model.h"

namespace pilepick {

/// \brief The candidate picks of records: features in pickFeatureNames() order, labels 1
/// where taking the pick would have been right.
struct PickRows {
  std::vector<double> values;  ///< row-major, one row per candidate pick
  std::vector<double> labels;
  std::vector<int> pile_start;  ///< per pile with at least one candidate: its first row
};

/// \brief Reads the `likely_picks` of the lines of `records` (decisions_piles.jsonl) whose
/// segmenter is `segmenter`. Throws InputError ("file: line N: problem") on a missing file, a
/// line that is not JSON, or a pick without `right` or with other features than
/// pickFeatureNames() (records of another pilepick).
PickRows readPickRecords(const std::vector<std::string>& records, const std::string& segmenter);

/// \brief What a ranker learned from, and how often its first pick is right on the piles
/// it learned from, against the first of the judge's own ranking.
struct PickTrainingReport {
  /// \brief How a ranker does on one set of records.
  struct Tally {
    int picks = 0, right = 0, piles = 0;
    int first_right = 0;         ///< piles whose first candidate, as the records ranked them, is right
    int ranker_first_right = 0;  ///< piles whose most probable candidate under the ranker is right
    double log_loss = 0;
  };
  Tally own;       ///< on the records it learned from
  Tally held_out;  ///< on records it did not see, when given
  std::string summary() const;
};

/// \brief Fits a pick ranker (a logistic regression or trees, by `fit`) to the candidate picks
/// of `records`. Throws InputError as readPickRecords does, and when no pick (or only one
/// label) is left for the segmenter. `held_out` records, when given, are not learned from:
/// the report says how the ranker does on them.
BlockingModel trainPickRanker(const std::vector<std::string>& records, const std::string& segmenter, const BlockingFit& fit,
                              PickTrainingReport* report = nullptr, const std::vector<std::string>& held_out = {});

}  // namespace pilepick
