#pragma once
/// \file
/// \brief `pilepick dataset generate`: settled piles, rendered from randomised views,
/// written as a BOP dataset with COCO-amodal annotations. Scene i draws all its
/// randomness from (dataset seed, i), so the bytes do not depend on threads, shards or
/// interruptions.
#include <optional>
#include <string>

namespace pilepick {

struct GenerateOptions {
  std::string config_path;
  std::string catalog_path;
  std::string out;
  int threads = 0;          ///< 0: all cores
  int shard_index = 0;      ///< this run makes scenes i with i % shard_count == shard_index
  int shard_count = 1;
  bool resume = false;      ///< keep the complete scenes already in `out`
  bool quiet = false;       ///< no progress line
  std::optional<double> min_visible_fraction;  ///< overrides the config's
};

struct GenerateReport {
  int scenes = 0;           ///< in the dataset
  int made = 0;             ///< by this run
  int kept = 0;             ///< already complete, kept
  int missing = 0;          ///< still to be made (other shards)
  bool merged = false;      ///< COCO files, camera and models written
  double physics_seconds = 0, render_seconds = 0, write_seconds = 0;  ///< summed over threads
  double wall_seconds = 0;
};

/// \brief Generates (or continues) a dataset. Throws InputError on a bad config or an
/// output folder holding something else.
GenerateReport generateDataset(const GenerateOptions& options);

}  // namespace pilepick
