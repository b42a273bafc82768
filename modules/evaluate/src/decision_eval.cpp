#include "pilepick/evaluate/decision_eval.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "percent.h"

namespace pilepick {
namespace {

std::string pct(int a, int b) { return percent(rate(a, b)) + " (" + std::to_string(a) + "/" + std::to_string(b) + ")"; }

// For rates of what should not happen: none of none is no rate at all.
std::string pctOfSome(int a, int b) { return b ? pct(a, b) : "— (0/0)"; }

}  // namespace

const std::vector<std::pair<const char*, int DecisionTally::*>>& tallyCounts() {
  using T = DecisionTally;
  static const std::vector<std::pair<const char*, int T::*>> counts{
      {"piles", &T::piles}, {"target_visible", &T::target_visible}, {"found_visible", &T::found_visible},
      {"target_visible10", &T::target_visible10}, {"found_visible10", &T::found_visible10},
      {"correct_pick", &T::correct_pick}, {"sweeps_when_visible", &T::sweeps_when_visible},
      {"hidden_piles", &T::hidden_piles}, {"sweeps_when_hidden", &T::sweeps_when_hidden},
      {"ltd_scored", &T::ltd_scored}, {"ltd_exact", &T::ltd_exact}, {"grasps", &T::grasps},
      {"valid_top3", &T::valid_top3}, {"no_grasp", &T::no_grasp}, {"plans_asked", &T::plans_asked},
      {"plans_found", &T::plans_found}, {"grasp_paths", &T::grasp_paths},
      {"grasp_paths_touching", &T::grasp_paths_touching}, {"sweep_paths", &T::sweep_paths},
      {"sweep_paths_touching", &T::sweep_paths_touching}};
  return counts;
}

DecisionTally& DecisionTally::operator+=(const DecisionTally& o) {
  for (const auto& [name, count] : tallyCounts()) this->*count += o.*count;
  planning_seconds.insert(planning_seconds.end(), o.planning_seconds.begin(), o.planning_seconds.end());
  return *this;
}

double rate(int a, int b) { return b ? static_cast<double>(a) / b : 1.0; }

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<std::size_t>(p * (values.size() - 1) + 0.5))];
}

std::string decisionJson(const std::vector<std::pair<std::string, DecisionTally>>& runs) {
  // Ordered: the rates first, in the markdown table's order, then the counts they come from.
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& [segmenter, t] : runs)
    out.push_back({{"segmenter", segmenter},
                   {"piles", t.piles},
                   {"finds_target", rate(t.found_visible, t.target_visible)},
                   {"finds_target_visible10", rate(t.found_visible10, t.target_visible10)},
                   {"correct_object_to_pick", rate(t.correct_pick, t.piles)},
                   {"false_sweeps", rate(t.sweeps_when_visible, t.target_visible)},
                   {"sweeps_when_hidden", rate(t.sweeps_when_hidden, t.hidden_piles)},
                   {"ltd_exact", rate(t.ltd_exact, t.ltd_scored)},
                   {"valid_grasp_top3", rate(t.valid_top3, t.grasps)},
                   {"no_grasp", rate(t.no_grasp, t.piles)},
                   {"plan_found", rate(t.plans_found, t.plans_asked)},
                   {"grasp_paths_touching", rate(t.grasp_paths_touching, t.grasp_paths)},
                   {"sweep_paths_touching", rate(t.sweep_paths_touching, t.sweep_paths)},
                   {"counts",
                    {{"target_visible", t.target_visible},
                     {"found_visible", t.found_visible},
                     {"target_visible10", t.target_visible10},
                     {"found_visible10", t.found_visible10},
                     {"correct_pick", t.correct_pick},
                     {"sweeps_when_visible", t.sweeps_when_visible},
                     {"hidden_piles", t.hidden_piles},
                     {"sweeps_when_hidden", t.sweeps_when_hidden},
                     {"ltd_scored", t.ltd_scored},
                     {"ltd_exact", t.ltd_exact},
                     {"grasps", t.grasps},
                     {"valid_top3", t.valid_top3},
                     {"no_grasp", t.no_grasp},
                     {"plans_asked", t.plans_asked},
                     {"plans_found", t.plans_found},
                     {"grasp_paths", t.grasp_paths},
                     {"grasp_paths_touching", t.grasp_paths_touching},
                     {"sweep_paths", t.sweep_paths},
                     {"sweep_paths_touching", t.sweep_paths_touching}}}});
  return out.dump(1) + "\n";
}

std::string planningTimes(const std::vector<std::pair<std::string, DecisionTally>>& runs) {
  std::ostringstream s;
  for (const auto& [segmenter, t] : runs) {
    char b[160];
    std::snprintf(b, sizeof b, "planning, %s masks: %zu plans, median %.1f ms, 95th percentile %.1f ms\n",
                  segmenter.c_str(), t.planning_seconds.size(), 1000 * percentile(t.planning_seconds, 0.5),
                  1000 * percentile(t.planning_seconds, 0.95));
    s << b;
  }
  return s.str();
}

std::string decisionMarkdown(const std::vector<std::pair<std::string, DecisionTally>>& runs) {
  std::ostringstream s;
  s << "| metric |";
  for (const auto& r : runs) s << " " << r.first << " masks |";
  s << "\n|---|";
  for (std::size_t k = 0; k < runs.size(); ++k) s << "---|";
  s << "\n";
  auto row = [&](const char* name, auto get) {
    s << "| " << name << " |";
    for (const auto& r : runs) s << " " << get(r.second) << " |";
    s << "\n";
  };
  row("finds target (visible at all)", [](const DecisionTally& t) { return pct(t.found_visible, t.target_visible); });
  row("finds target (visible fraction >= 10 %)", [](const DecisionTally& t) { return pct(t.found_visible10, t.target_visible10); });
  row("correct object to pick", [](const DecisionTally& t) { return pct(t.correct_pick, t.piles); });
  row("valid grasp among the top 3 candidates", [](const DecisionTally& t) { return pct(t.valid_top3, t.grasps); });
  row("named object without a grasp (no action)", [](const DecisionTally& t) { return pct(t.no_grasp, t.piles); });
  row("false sweeps (target visible)", [](const DecisionTally& t) { return pct(t.sweeps_when_visible, t.target_visible); });
  row("sweeps when the target is hidden", [](const DecisionTally& t) { return pct(t.sweeps_when_hidden, t.hidden_piles); });
  row("picking order (LTD) exact", [](const DecisionTally& t) { return pct(t.ltd_exact, t.ltd_scored); });
  row("a path planned for the grasp or sweep", [](const DecisionTally& t) { return pct(t.plans_found, t.plans_asked); });
  row("planned grasp paths touching another true object or a fixture",
      [](const DecisionTally& t) { return pctOfSome(t.grasp_paths_touching, t.grasp_paths); });
  row("planned sweep paths touching a wall, the floor or the table",
      [](const DecisionTally& t) { return pctOfSome(t.sweep_paths_touching, t.sweep_paths); });

  return s.str();
}

}  // namespace pilepick
