#pragma once
/// \file
/// \brief `pilepick episode`: one closed-loop episode on a scene file or a dropped pile,
/// with its record and its pictures written to a folder.
#include <cstdint>
#include <optional>
#include <string>

#include "pilepick/loop/episode.h"

namespace pilepick {

/// \brief What to run and where to write it.
struct EpisodeJob {
  std::string scene;                  ///< a scene YAML (its objects settle first), or empty:
  std::optional<std::uint64_t> seed;  ///< a pile of `objects` random classes dropped with this seed
  int objects = 12;
  std::string bench;                  ///< or a bench config and
  int pile = -1;                      ///< the index of one of its piles (its target, seed and step limit)
  std::string target;                 ///< the class to fetch (a bench pile's when empty)
  EpisodeSettings settings;
  std::string out;
};

/// \brief Runs the episode and writes into `out`: episode.json (every step: what was
/// seen, decided, planned and executed, what moved), times.json (the stage times),
/// contact.png (every step's decision in one sheet) and steps/NN/ with decision.png,
/// decision.json, plan.json, occupancy.ot, view.png and view.html. Checks the target (a
/// catalog class present in the pile) and the settings before anything runs; throws
/// InputError on bad input.
EpisodeRecord runEpisodeJob(const EpisodeJob& job);

}  // namespace pilepick
