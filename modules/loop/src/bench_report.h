#pragma once
// Internal to the loop module: one benchmark episode as its JSON line says it, and the
// report made of many.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pilepick::bench_detail {

/// What the report needs of one episode (its line in episodes*.jsonl).
struct EpisodeLine {
  int pile = 0;
  std::string segmenter, policy, target;
  bool hidden_at_start = false;
  bool success = false;
  std::string end;
  std::string last_step;  // what the last step decided and, when it moved nothing, why
  int actions = 0, sweeps = 0, wrong_picks = 0, disturbed = 0, fell_out = 0, planning_failures = 0,
      grasps_failed = 0, steps = 0;
};

/// Stage times of one episode's steps, seconds (its line in times*.jsonl).
struct TimesLine {
  int pile = 0;
  std::string segmenter, policy;
  std::map<std::string, std::vector<double>> stages;  // render, segment, perceive, decide, plan, execute
};

nlohmann::ordered_json encode(const EpisodeLine& e);
EpisodeLine decodeEpisode(const nlohmann::json& j);
nlohmann::ordered_json encode(const TimesLine& t);
TimesLine decodeTimes(const nlohmann::json& j);

/// The stages, in the order a step runs them.
const std::vector<std::string>& stageNames();

/// Writes report.json and report.md (no times: the same bytes for the same episodes,
/// whatever ran them) and report.html (with the times) into `out`. `bench` is bench.json.
void writeReport(const std::string& out, const nlohmann::ordered_json& bench, std::vector<EpisodeLine> episodes,
                 const std::vector<TimesLine>& times);

}  // namespace pilepick::bench_detail
