#pragma once
/// \file
/// \brief `pilepick train-blocking`: a learned blocking judge from the pair tables
/// `eval-decisions --pairs` writes.
#include <string>
#include <vector>

#include "pilepick/decision/blocking_model.h"

namespace pilepick {

/// \brief What a fit learned from and how well it separates its own pairs, and, when it was
/// given pairs held out, how well it predicts them.
struct BlockingTrainingReport {
  int pairs = 0, positives = 0;
  int true_positives = 0, false_positives = 0, false_negatives = 0;  ///< at probability 0.5
  double log_loss = 0;                                             ///< mean, on its own pairs
  int held_out_pairs = 0;
  double held_out_log_loss = 0;  ///< mean, on the held-out pairs
  std::string summary() const;
};

/// \brief The rows of pair tables whose segmenter is `segmenter`: features in
/// blockingFeatureNames() order, labels 1 where the first segment truly blocks the second.
struct PairRows {
  std::vector<double> values;  ///< row-major, one row per pair
  std::vector<double> labels;
};

/// \brief Reads `tables` (see trainBlocking for the errors); rows of other segmenters are
/// skipped, and so are pairs where either segment scores under `min_score`.
PairRows readPairTables(const std::vector<std::string>& tables, const std::string& segmenter, double min_score = 0);

/// \brief Fits a model to the rows of `tables` whose segmenter is `segmenter`. Throws
/// InputError ("file: line N: problem") on a table that is missing, has another header
/// than blockingPairsHeader(), or holds a malformed or non-finite row, and when no row (or
/// only one label) is left for the segmenter. `held_out`, when not empty, are tables the fit
/// does not see, whose log loss goes into the report; all their pairs count, whatever
/// `min_score`. The fit learns only from pairs whose two segments both score `min_score` or
/// more: a doubtful detection's mask teaches the detector's mistakes, not the pile's geometry.
BlockingModel trainBlocking(const std::vector<std::string>& tables, const std::string& segmenter, const BlockingFit& fit,
                            BlockingTrainingReport* report = nullptr, const std::vector<std::string>& held_out = {},
                            double min_score = 0);

}  // namespace pilepick
