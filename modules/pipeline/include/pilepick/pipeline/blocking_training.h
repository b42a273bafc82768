#pragma once
/// \file
/// \brief `pilepick train-blocking`: a learned blocking judge from the pair tables
/// `eval-decisions --pairs` writes.
#include <string>
#include <vector>

#include "pilepick/decision/blocking_model.h"

namespace pilepick {

/// \brief What a fit learned from and how well it separates its own pairs.
struct BlockingTrainingReport {
  int pairs = 0, positives = 0;
  int true_positives = 0, false_positives = 0, false_negatives = 0;  ///< at probability 0.5
  std::string summary() const;
};

/// \brief Fits a model to the rows of `tables` whose segmenter is `segmenter`. Throws
/// InputError ("file: line N: problem") on a table that is missing, has another header
/// than blockingPairsHeader(), or holds a malformed or non-finite row, and when no row (or
/// only one label) is left for the segmenter.
BlockingModel trainBlocking(const std::vector<std::string>& tables, const std::string& segmenter, const BlockingFit& fit,
                            BlockingTrainingReport* report = nullptr);

}  // namespace pilepick
