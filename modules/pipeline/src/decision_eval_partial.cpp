#include "decision_eval_partial.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "pilepick/core/read_file.h"

namespace pilepick {

std::string encodePileRecords(const PileRecords& records, const std::string& run) {
  nlohmann::json tallies = nlohmann::json::array();
  for (const DecisionTally& t : records.tallies) {
    nlohmann::json j = {{"planning_seconds", t.planning_seconds}};
    for (const auto& [name, count] : tallyCounts()) j[name] = t.*count;
    tallies.push_back(j);
  }
  return nlohmann::json({{"run", run}, {"tallies", tallies}, {"lines", records.lines}, {"pairs", records.pairs},
                         {"scene", records.scene}})
      .dump();
}

std::optional<PileRecords> readPileRecords(const std::string& path, const std::string& run, std::size_t segmenters) {
  if (!std::filesystem::is_regular_file(path)) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(readWholeFile(path));
    if (j.at("run").get<std::string>() != run || j.at("tallies").size() != segmenters) return std::nullopt;
    PileRecords r;
    for (const nlohmann::json& t : j.at("tallies")) {
      DecisionTally tally;
      for (const auto& [name, count] : tallyCounts()) tally.*count = t.at(name).get<int>();
      tally.planning_seconds = t.at("planning_seconds").get<std::vector<double>>();
      r.tallies.push_back(std::move(tally));
    }
    r.lines = j.at("lines").get<std::vector<std::string>>();
    r.pairs = j.at("pairs").get<std::vector<std::string>>();
    r.scene = j.at("scene").get<std::string>();
    return r;
  } catch (const std::exception&) {
    return std::nullopt;  // written by a run killed before its rename: the pile runs again
  }
}

}  // namespace pilepick
