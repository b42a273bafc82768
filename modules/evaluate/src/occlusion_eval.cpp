#include "pilepick/evaluate/occlusion_eval.h"

#include <set>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "percent.h"

namespace pilepick {

OcclusionTally& OcclusionTally::operator+=(const OcclusionTally& o) {
  images += o.images;
  predicted_edges += o.predicted_edges;
  correct_edges += o.correct_edges;
  true_edges += o.true_edges;
  recalled_edges += o.recalled_edges;
  predicted_uncovered += o.predicted_uncovered;
  correct_uncovered += o.correct_uncovered;
  overlap_pixels += o.overlap_pixels;
  owned_correctly += o.owned_correctly;
  return *this;
}

OcclusionTally scoreOcclusion(const OcclusionGraph& predicted, const OcclusionGraph& truth, const std::vector<int>& match) {
  OcclusionTally t;
  t.images = 1;
  std::set<std::pair<int, int>> true_edges, ambiguous;
  for (const auto& e : truth.edges) {
    true_edges.insert({e.occluder, e.occludee});
    if (e.ambiguous) ambiguous.insert({std::min(e.occluder, e.occludee), std::max(e.occluder, e.occludee)});
  }
  auto mapped = [&](int k) { return k >= 0 && k < static_cast<int>(match.size()) ? match[k] : -1; };
  std::set<std::pair<int, int>> predicted_true;  // predicted edges in true node ids
  for (const auto& e : predicted.edges) {
    ++t.predicted_edges;
    const int a = mapped(e.occluder), b = mapped(e.occludee);
    if (a < 0 || b < 0 || a == b) continue;
    predicted_true.insert({a, b});
    const bool either_way = ambiguous.count({std::min(a, b), std::max(a, b)}) > 0;
    if (true_edges.count({a, b}) || (either_way && true_edges.count({b, a}))) ++t.correct_edges;
  }
  t.true_edges = static_cast<int>(true_edges.size());
  for (const auto& [a, b] : true_edges) {
    const bool either_way = ambiguous.count({std::min(a, b), std::max(a, b)}) > 0;
    if (predicted_true.count({a, b}) || (either_way && predicted_true.count({b, a}))) ++t.recalled_edges;
  }
  for (int k = 0; k < predicted.size; ++k) {
    const int a = mapped(k);
    if (a < 0 || !predicted.uncovered(k)) continue;
    ++t.predicted_uncovered;
    if (truth.uncovered(a)) ++t.correct_uncovered;
  }
  return t;
}

std::string occlusionJson(const std::vector<std::pair<std::string, OcclusionTally>>& runs) {
  // Ordered: a run's counts follow its rates, as the markdown table reads.
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& [label, t] : runs)
    out.push_back({{"run", label},
                   {"images", t.images},
                   {"edge_precision", t.precision()},
                   {"edge_recall", t.recall()},
                   {"top_of_pile_accuracy", t.topAccuracy()},
                   {"predicted_edges", t.predicted_edges},
                   {"correct_edges", t.correct_edges},
                   {"true_edges", t.true_edges},
                   {"recalled_edges", t.recalled_edges},
                   {"predicted_uncovered", t.predicted_uncovered},
                   {"correct_uncovered", t.correct_uncovered},
                   {"overlap_pixels", t.overlap_pixels},
                   {"overlap_ownership", t.ownership()}});
  return out.dump(1) + "\n";
}

std::string occlusionMarkdown(const std::vector<std::pair<std::string, OcclusionTally>>& runs) {
  std::ostringstream s;
  s << "| masks | images | edge precision | edge recall | top-of-pile accuracy | true edges | overlap pixels owned right |\n"
    << "|---|---|---|---|---|---|---|\n";
  for (const auto& [label, t] : runs)
    s << "| " << label << " | " << t.images << " | " << percent(t.precision()) << " | " << percent(t.recall()) << " | "
      << percent(t.topAccuracy()) << " | " << t.true_edges << " | "
      << (t.overlap_pixels ? percent(t.ownership()) : std::string("—")) << " |\n";
  return s.str();
}

}  // namespace pilepick
