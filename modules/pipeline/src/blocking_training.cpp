#include "pilepick/pipeline/blocking_training.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "pilepick/core/error.h"
#include "pilepick/decision/blocking.h"
#include "pilepick/pipeline/decision_eval_job.h"

namespace pilepick {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out(1);
  for (const char c : line) {
    if (c == ',') out.emplace_back();
    else if (c != '\r') out.back() += c;
  }
  return out;
}

std::string number(const char* format, double v) {
  char b[32];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

// Clipped, so one sure mistake costs a lot but not infinitely much.
double logLoss(double p, bool real) { return -std::log(std::clamp(real ? p : 1 - p, 1e-12, 1.0)); }

}  // namespace

std::string BlockingTrainingReport::summary() const {
  auto pct = [](int a, int b) { return b ? std::to_string(static_cast<int>(std::lround(100.0 * a / b))) + " %" : std::string("-"); };
  return std::to_string(pairs) + " pairs, " + std::to_string(positives) + " blocking; on them at 0.5: precision " +
         pct(true_positives, true_positives + false_positives) + ", recall " + pct(true_positives, positives) +
         ", log loss " + number("%.4f", log_loss) +
         (held_out_pairs ? "; " + std::to_string(held_out_pairs) + " held-out pairs: log loss " + number("%.4f", held_out_log_loss)
                         : std::string());
}

PairRows readPairTables(const std::vector<std::string>& tables, const std::string& segmenter, double min_score) {
  const std::vector<std::string>& names = blockingFeatureNames();
  const std::size_t columns = 7 + names.size();
  auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const std::size_t blocker_score = column("blocker_score"), blocked_score = column("blocked_score");
  std::vector<double> row(names.size());
  PairRows rows;
  std::vector<double>& values = rows.values;
  std::vector<double>& labels = rows.labels;
  for (const auto& path : tables) {
    std::ifstream in(path);
    if (!in) throw InputError(path, "", "cannot open the pair table");
    std::string line;
    if (!std::getline(in, line)) throw InputError(path, "line 1", "empty; expected the header of eval-decisions --pairs");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line != blockingPairsHeader())
      throw InputError(path, "line 1", "another header than eval-decisions --pairs writes (other features?)");
    for (int number = 2; std::getline(in, line); ++number) {
      if (line.empty() || line == "\r") continue;
      const std::vector<std::string> cells = split(line);
      const std::string where = "line " + std::to_string(number);
      if (cells.size() != columns)
        throw InputError(path, where, std::to_string(cells.size()) + " cells, expected " + std::to_string(columns));
      if (cells[0] != segmenter) continue;
      if (cells[6] != "0" && cells[6] != "1") throw InputError(path, where + ": blocks", "must be 0 or 1");
      for (std::size_t k = 7; k < columns; ++k) {
        char* end = nullptr;
        const double v = std::strtod(cells[k].c_str(), &end);
        if (cells[k].empty() || *end != '\0' || !std::isfinite(v))
          throw InputError(path, where + ": " + names[k - 7], "'" + cells[k] + "' is not a finite number");
        row[k - 7] = v;
      }
      if (row[blocker_score] < min_score || row[blocked_score] < min_score) continue;
      labels.push_back(cells[6] == "1" ? 1.0 : 0.0);
      values.insert(values.end(), row.begin(), row.end());
    }
  }
  return rows;
}

BlockingModel trainBlocking(const std::vector<std::string>& tables, const std::string& segmenter, const BlockingFit& fit,
                            BlockingTrainingReport* report, const std::vector<std::string>& held_out, double min_score) {
  const std::vector<std::string>& names = blockingFeatureNames();
  const PairRows rows = readPairTables(tables, segmenter, min_score);
  const std::vector<double>& values = rows.values;
  const std::vector<double>& labels = rows.labels;
  const std::string all = tables.empty() ? std::string("(no table)") : tables.front();
  if (labels.empty())
    throw InputError(all, "segmenter",
                     "no pair of segmenter '" + segmenter + "' in the tables" +
                         (min_score > 0 ? " whose segments both score " + number("%g", min_score) + " or more" : std::string()));
  const Eigen::Index n = static_cast<Eigen::Index>(labels.size()), d = static_cast<Eigen::Index>(names.size());
  const Eigen::MatrixXd x = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(values.data(), n, d);
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(labels.data(), n);
  if (y.sum() == 0 || y.sum() == n) throw InputError(all, "blocks", "every pair of segmenter '" + segmenter + "' has the same label");
  BlockingModel model = fitBlockingModel(names, x, y, fit);
  if (report) {
    *report = {};
    report->pairs = static_cast<int>(n);
    for (Eigen::Index r = 0; r < n; ++r) {
      const std::vector<double> row(values.begin() + r * d, values.begin() + (r + 1) * d);
      const double p = model.probability(row);
      const bool said = p >= 0.5, real = y[r] > 0.5;
      report->positives += real;
      report->true_positives += said && real;
      report->false_positives += said && !real;
      report->false_negatives += !said && real;
      report->log_loss += logLoss(p, real) / static_cast<double>(n);
    }
    if (!held_out.empty()) {
      const PairRows test = readPairTables(held_out, segmenter);
      const std::size_t m = test.labels.size();
      if (m == 0) throw InputError(held_out.front(), "segmenter", "no pair of segmenter '" + segmenter + "' in the held-out tables");
      report->held_out_pairs = static_cast<int>(m);
      for (std::size_t r = 0; r < m; ++r) {
        const std::vector<double> row(test.values.begin() + static_cast<std::ptrdiff_t>(r * names.size()),
                                      test.values.begin() + static_cast<std::ptrdiff_t>((r + 1) * names.size()));
        report->held_out_log_loss += logLoss(model.probability(row), test.labels[r] > 0.5) / static_cast<double>(m);
      }
    }
  }
  return model;
}

}  // namespace pilepick
