#include "pilepick/pipeline/pick_ranker_training.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "pilepick/core/error.h"
#include "pilepick/decision/likely_picks.h"

namespace pilepick {

PickRows readPickRecords(const std::vector<std::string>& records, const std::string& segmenter) {
  const std::size_t n = pickFeatureNames().size();
  PickRows rows;
  for (const auto& path : records) {
    std::ifstream in(path);
    if (!in) throw InputError(path, "", "cannot open the records");
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      const std::string where = "line " + std::to_string(number);
      if (line.empty()) continue;
      const nlohmann::json r = nlohmann::json::parse(line, nullptr, false);
      if (r.is_discarded() || !r.is_object()) throw InputError(path, where, "not JSON");
      if (!r.contains("segmenter") || r["segmenter"] != segmenter) continue;
      if (!r.contains("likely_picks") || !r["likely_picks"].is_array()) continue;
      const nlohmann::json& picks = r["likely_picks"];
      for (std::size_t k = 0; k < picks.size(); ++k) {
        const nlohmann::json& p = picks[k];
        if (!p.is_object() || !p.contains("right") || !p["right"].is_boolean())
          throw InputError(path, where, "likely_picks[" + std::to_string(k) + "] has no right");
        if (!p.contains("features") || !p["features"].is_array() || p["features"].size() != n)
          throw InputError(path, where,
                           "likely_picks[" + std::to_string(k) + "] does not hold the " + std::to_string(n) +
                               " pick features of this pilepick; decide the piles again");
        for (const auto& v : p["features"]) {
          if (!v.is_number() || !std::isfinite(v.get<double>()))
            throw InputError(path, where, "likely_picks[" + std::to_string(k) + "] holds a feature that is not a finite number");
          rows.values.push_back(v.get<double>());
        }
        rows.labels.push_back(p["right"].get<bool>() ? 1 : 0);
      }
      if (!picks.empty()) rows.pile_start.push_back(static_cast<int>(rows.labels.size() - picks.size()));
    }
  }
  return rows;
}

namespace {

PickTrainingReport::Tally tally(const BlockingModel& ranker, const PickRows& rows) {
  const std::size_t d = pickFeatureNames().size(), n = rows.labels.size();
  PickTrainingReport::Tally t;
  t.picks = static_cast<int>(n);
  t.piles = static_cast<int>(rows.pile_start.size());
  std::vector<double> p(n);
  for (std::size_t r = 0; r < n; ++r) {
    const auto at = rows.values.begin() + static_cast<std::ptrdiff_t>(r * d);
    p[r] = ranker.probability(std::vector<double>(at, at + static_cast<std::ptrdiff_t>(d)));
    const bool right = rows.labels[r] > 0.5;
    t.right += right;
    t.log_loss -= std::log(std::clamp(right ? p[r] : 1 - p[r], 1e-12, 1.0)) / static_cast<double>(n);
  }
  // Each pile's picks are consecutive rows.
  for (std::size_t k = 0; k < rows.pile_start.size(); ++k) {
    if (rows.labels[static_cast<std::size_t>(rows.pile_start[k])] > 0.5) ++t.first_right;
    const auto begin = p.begin() + rows.pile_start[k];
    const auto end = k + 1 < rows.pile_start.size() ? p.begin() + rows.pile_start[k + 1] : p.end();
    if (rows.labels[static_cast<std::size_t>(std::max_element(begin, end) - p.begin())] > 0.5) ++t.ranker_first_right;
  }
  return t;
}

std::string describe(const PickTrainingReport::Tally& t) {
  char b[256];
  std::snprintf(b, sizeof b,
                "%d candidate picks of %d piles, %d right; the first is right in %d piles as the judge ranks them, "
                "in %d as the ranker does; log loss %.4f",
                t.picks, t.piles, t.right, t.first_right, t.ranker_first_right, t.log_loss);
  return b;
}

}  // namespace

std::string PickTrainingReport::summary() const {
  return describe(own) + (held_out.picks ? "; held out: " + describe(held_out) : std::string());
}

BlockingModel trainPickRanker(const std::vector<std::string>& records, const std::string& segmenter, const BlockingFit& fit,
                              PickTrainingReport* report, const std::vector<std::string>& held_out) {
  const PickRows rows = readPickRecords(records, segmenter);
  const PickRows unseen = held_out.empty() ? PickRows{} : readPickRecords(held_out, segmenter);
  const std::vector<std::string>& names = pickFeatureNames();
  const Eigen::Index d = static_cast<Eigen::Index>(names.size());
  const Eigen::Index n = static_cast<Eigen::Index>(rows.labels.size());
  const std::string what = records.size() == 1 ? records.front() : records.front() + " and the others";
  if (n == 0) throw InputError(what, "likely_picks", "no candidate pick of the segmenter " + segmenter);
  const Eigen::MatrixXd x = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      rows.values.data(), n, d);
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(rows.labels.data(), n);
  if (y.sum() <= 0 || y.sum() >= static_cast<double>(n)) throw InputError(what, "likely_picks", "the picks hold one label only");
  BlockingModel ranker = fitBlockingModel(names, x, y, fit);
  if (report) {
    report->own = tally(ranker, rows);
    report->held_out = held_out.empty() ? PickTrainingReport::Tally{} : tally(ranker, unseen);
  }
  return ranker;
}

}  // namespace pilepick
