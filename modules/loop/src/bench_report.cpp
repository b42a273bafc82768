#include "bench_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string_view>

#include "pilepick/core/atomic_file.h"

namespace pilepick {
namespace embedded {
extern const std::string_view kBenchReportTemplate;
extern const std::string_view kChartJs;
}  // namespace embedded

namespace bench_detail {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;
namespace fs = std::filesystem;

std::string percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100 * fraction);
  return buf;
}

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - (q > 0 ? 1 : 0);
  return v[std::min(i, v.size() - 1)];
}

// Everything the report says of one (policy, segmenter), from its episodes.
struct Run {
  std::string policy, segmenter;
  int episodes = 0, successes = 0, hidden = 0, hidden_successes = 0;
  int actions_to_success = 0, sweeps = 0, wrong_picks = 0, disturbed = 0, fell_out = 0, planning_failures = 0,
      grasps_failed = 0;
  std::vector<int> success_within;  // [k-1]: successes within k actions
  std::vector<int> actions;         // [k]: episodes of k actions
};

ordered_json runJson(const Run& r) {
  const double n = std::max(1, r.episodes);
  ordered_json within = ordered_json::array();
  for (int c : r.success_within) within.push_back(c / n);
  return {{"policy", r.policy},
          {"segmenter", r.segmenter},
          {"episodes", r.episodes},
          {"success", r.successes / n},
          {"success_hidden_at_start", r.hidden ? static_cast<double>(r.hidden_successes) / r.hidden : 1.0},
          {"actions_to_success", r.successes ? static_cast<double>(r.actions_to_success) / r.successes : 0.0},
          {"sweeps_per_episode", r.sweeps / n},
          {"wrong_picks_per_episode", r.wrong_picks / n},
          {"disturbed_per_episode", r.disturbed / n},
          {"fell_out", r.fell_out},
          {"planning_failures", r.planning_failures},
          {"grasps_failed_on_true_shape", r.grasps_failed},
          {"success_within", within},
          {"actions", r.actions},
          {"counts", {{"successes", r.successes}, {"hidden_at_start", r.hidden}, {"hidden_successes", r.hidden_successes},
                      {"sweeps", r.sweeps}, {"wrong_picks", r.wrong_picks}, {"disturbed", r.disturbed}}}};
}

}  // namespace

const std::vector<std::string>& stageNames() {
  static const std::vector<std::string> names{"render", "segment", "perceive", "decide", "plan", "execute"};
  return names;
}

ordered_json encode(const EpisodeLine& e) {
  return {{"pile", e.pile},         {"segmenter", e.segmenter}, {"policy", e.policy},
          {"target", e.target},     {"hidden_at_start", e.hidden_at_start},
          {"success", e.success},   {"end", e.end},             {"actions", e.actions},
          {"sweeps", e.sweeps},     {"wrong_picks", e.wrong_picks}, {"disturbed", e.disturbed},
          {"fell_out", e.fell_out}, {"planning_failures", e.planning_failures},
          {"grasps_failed_on_true_shape", e.grasps_failed}, {"steps", e.steps},
          {"last_step", e.last_step}};
}

EpisodeLine decodeEpisode(const json& j) {
  EpisodeLine e;
  e.pile = j.at("pile").get<int>();
  e.segmenter = j.at("segmenter").get<std::string>();
  e.policy = j.at("policy").get<std::string>();
  e.target = j.at("target").get<std::string>();
  e.hidden_at_start = j.at("hidden_at_start").get<bool>();
  e.success = j.at("success").get<bool>();
  e.end = j.at("end").get<std::string>();
  e.actions = j.at("actions").get<int>();
  e.sweeps = j.at("sweeps").get<int>();
  e.wrong_picks = j.at("wrong_picks").get<int>();
  e.disturbed = j.at("disturbed").get<int>();
  e.fell_out = j.at("fell_out").get<int>();
  e.planning_failures = j.at("planning_failures").get<int>();
  e.grasps_failed = j.at("grasps_failed_on_true_shape").get<int>();
  e.steps = j.at("steps").get<int>();
  e.last_step = j.value("last_step", "");
  return e;
}

ordered_json encode(const TimesLine& t) {
  ordered_json j = {{"pile", t.pile}, {"segmenter", t.segmenter}, {"policy", t.policy}};
  for (const std::string& s : stageNames()) j[s] = t.stages.count(s) ? t.stages.at(s) : std::vector<double>{};
  return j;
}

TimesLine decodeTimes(const json& j) {
  TimesLine t;
  t.pile = j.at("pile").get<int>();
  t.segmenter = j.at("segmenter").get<std::string>();
  t.policy = j.at("policy").get<std::string>();
  for (const std::string& s : stageNames()) t.stages[s] = j.at(s).get<std::vector<double>>();
  return t;
}

void writeReport(const std::string& out_dir, const ordered_json& bench, std::vector<EpisodeLine> episodes,
                 const std::vector<TimesLine>& times) {
  const fs::path out = out_dir;
  const int limit = bench.at("step_limit").get<int>();
  std::vector<Run> runs;
  for (const auto& segmenter : bench.at("segmenters"))
    for (const auto& policy : bench.at("policies")) {
      Run r;
      r.policy = policy.get<std::string>();
      r.segmenter = segmenter.get<std::string>();
      r.success_within.assign(static_cast<std::size_t>(limit), 0);
      r.actions.assign(static_cast<std::size_t>(limit) + 1, 0);
      runs.push_back(r);
    }
  std::sort(episodes.begin(), episodes.end(), [](const EpisodeLine& a, const EpisodeLine& b) {
    return std::tie(a.pile, a.segmenter, a.policy) < std::tie(b.pile, b.segmenter, b.policy);
  });
  for (const EpisodeLine& e : episodes) {
    const auto run = std::find_if(runs.begin(), runs.end(),
                                  [&](const Run& r) { return r.policy == e.policy && r.segmenter == e.segmenter; });
    if (run == runs.end()) continue;
    Run& r = *run;
    ++r.episodes;
    r.hidden += e.hidden_at_start;
    if (e.success) {
      ++r.successes;
      r.hidden_successes += e.hidden_at_start;
      r.actions_to_success += e.actions;
      for (int k = std::max(1, e.actions); k <= limit; ++k) ++r.success_within[static_cast<std::size_t>(k - 1)];
    }
    ++r.actions[static_cast<std::size_t>(std::clamp(e.actions, 0, limit))];
    r.sweeps += e.sweeps;
    r.wrong_picks += e.wrong_picks;
    r.disturbed += e.disturbed;
    r.fell_out += e.fell_out;
    r.planning_failures += e.planning_failures;
    r.grasps_failed += e.grasps_failed;
  }

  ordered_json report;
  report["bench"] = bench;
  ordered_json list = ordered_json::array();
  for (const Run& r : runs) list.push_back(runJson(r));
  report["runs"] = list;
  writeFileAtomically(out / "report.json", report.dump(2) + "\n");

  // The table, for the .md and the page.
  const std::vector<std::string> columns{"policy", "masks", "episodes", "target out", "of those hidden at start",
                                         "actions to success", "sweeps / episode", "wrong picks / episode",
                                         "disturbed / episode", "fell out", "planning failures", "grasps failed on the true shape"};
  std::vector<std::vector<std::string>> rows;
  for (const Run& r : runs) {
    const ordered_json j = runJson(r);
    rows.push_back({r.policy, r.segmenter, std::to_string(r.episodes),
                    percent(j["success"]) + " (" + std::to_string(r.successes) + ")",
                    r.hidden ? percent(j["success_hidden_at_start"]) + " (" + std::to_string(r.hidden_successes) + "/" +
                                   std::to_string(r.hidden) + ")"
                             : "-",
                    fixed(j["actions_to_success"], 2), fixed(j["sweeps_per_episode"], 2),
                    fixed(j["wrong_picks_per_episode"], 2), fixed(j["disturbed_per_episode"], 2),
                    std::to_string(r.fell_out), std::to_string(r.planning_failures), std::to_string(r.grasps_failed)});
  }
  const std::string title = "bench " + bench.at("name").get<std::string>() + ": " +
                            std::to_string(bench.at("piles").get<int>()) + " piles x " +
                            std::to_string(bench.at("objects").get<int>()) + " objects, seed " +
                            std::to_string(bench.at("seed").get<std::uint64_t>()) + ", at most " +
                            std::to_string(limit) + " actions";
  std::string md = "# " + title + "\n\n|";
  for (const std::string& c : columns) md += " " + c + " |";
  md += "\n|";
  for (std::size_t i = 0; i < columns.size(); ++i) md += "---|";
  md += "\n";
  for (const auto& row : rows) {
    md += "|";
    for (const std::string& c : row) md += " " + c + " |";
    md += "\n";
  }
  md += "\nTarget out: within the step limit. Wrong pick: an object taken out that neither is of the target's "
        "class nor must go before one of it. Disturbed: moved more than 1 cm without being taken. Fell out: left "
        "the bin without being taken.\n";
  writeFileAtomically(out / "report.md", md);

  // The page: the same table, and the plots (stage times included).
  ordered_json page;
  page["title"] = title;
  page["step_limit"] = limit;
  page["notes"] = {"Every policy ran on the same piles with the same seeds.",
                   "Times: seconds per step on this machine; they are not part of report.json."};
  page["table"] = {{"columns", columns}, {"rows", rows}};
  ordered_json page_runs = ordered_json::array();
  for (const Run& r : runs) {
    const ordered_json j = runJson(r);
    ordered_json median, p95;
    for (const std::string& s : stageNames()) {
      std::vector<double> all;
      for (const TimesLine& t : times)
        if (t.policy == r.policy && t.segmenter == r.segmenter && t.stages.count(s))
          all.insert(all.end(), t.stages.at(s).begin(), t.stages.at(s).end());
      median[s] = std::round(10000 * quantile(all, 0.5)) / 10;  // ms to a tenth
      p95[s] = std::round(10000 * quantile(all, 0.95)) / 10;
    }
    page_runs.push_back({{"name", r.policy + ", " + r.segmenter + " masks"},
                         {"success_within", j["success_within"]},
                         {"actions", r.actions},
                         {"stage_median_ms", median},
                         {"stage_p95_ms", p95}});
  }
  page["runs"] = page_runs;

  // Stage times apart (they differ from run to run): per run, median and 95th percentile
  // over every step, and of one look-decide-plan cycle (render to plan).
  ordered_json time_runs = ordered_json::array();
  for (const Run& r : runs) {
    ordered_json stages;
    std::vector<double> cycles;
    for (const TimesLine& t : times) {
      if (t.policy != r.policy || t.segmenter != r.segmenter) continue;
      const std::size_t steps = t.stages.count("render") ? t.stages.at("render").size() : 0;
      for (std::size_t k = 0; k < steps; ++k) {
        double cycle = 0;
        for (const char* s : {"render", "segment", "perceive", "decide", "plan"})
          if (t.stages.count(s) && k < t.stages.at(s).size()) cycle += t.stages.at(s)[k];
        cycles.push_back(cycle);
      }
    }
    for (const std::string& s : stageNames()) {
      std::vector<double> all;
      for (const TimesLine& t : times)
        if (t.policy == r.policy && t.segmenter == r.segmenter && t.stages.count(s))
          all.insert(all.end(), t.stages.at(s).begin(), t.stages.at(s).end());
      stages[s] = {{"median", quantile(all, 0.5)}, {"p95", quantile(all, 0.95)}};
    }
    stages["cycle"] = {{"median", quantile(cycles, 0.5)}, {"p95", quantile(cycles, 0.95)}};
    time_runs.push_back({{"policy", r.policy}, {"segmenter", r.segmenter}, {"seconds", stages}});
  }
  writeFileAtomically(out / "times.json", ordered_json{{"runs", time_runs}}.dump(2) + "\n");
  std::string data;
  for (const char c : page.dump()) data += c == '<' ? std::string("\\u003c") : std::string(1, c);
  std::string html(embedded::kBenchReportTemplate);
  const auto replace = [&](std::string_view placeholder, std::string_view with) {
    const std::size_t at = html.find(placeholder);
    if (at == std::string::npos) throw std::logic_error("bench report template lacks " + std::string(placeholder));
    html.replace(at, placeholder.size(), with);
  };
  replace("/*@DATA@*/", data);
  replace("/*@CHART@*/", embedded::kChartJs);
  writeFileAtomically(out / "report.html", html);
}

}  // namespace bench_detail
}  // namespace pilepick
