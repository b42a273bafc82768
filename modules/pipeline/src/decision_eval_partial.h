#pragma once
// What eval-decisions keeps of each finished pile while it runs, so that a killed run goes
// on where it stopped and ends with the bytes of an uninterrupted one.
#include <optional>
#include <string>
#include <vector>

#include "pilepick/evaluate/decision_eval.h"

namespace pilepick {

/// What one pile gave, for every segmenter run on it.
struct PileRecords {
  std::vector<DecisionTally> tallies;
  std::vector<std::string> lines, pairs;
  std::string scene;
};

/// The records as a file's text, `run` naming what was run (config, overrides, records).
std::string encodePileRecords(const PileRecords& records, const std::string& run);

/// The records of a file encodePileRecords wrote for the same `run` and `segmenters`
/// segmenters; nothing when the file is missing, cut short or of another run.
std::optional<PileRecords> readPileRecords(const std::string& path, const std::string& run, std::size_t segmenters);

}  // namespace pilepick
