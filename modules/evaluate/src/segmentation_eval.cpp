#include "pilepick/evaluate/segmentation_eval.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <sstream>

#include <nlohmann/json.hpp>

namespace pilepick {
namespace {

double iou(const Rle& a, const Rle& b, std::uint64_t area_a, std::uint64_t area_b) {
  const std::uint64_t inter = rleIntersection(a, b);
  const std::uint64_t uni = area_a + area_b - inter;
  return uni ? static_cast<double>(inter) / uni : 0.0;
}

// Per image: truths, predictions (by falling score) and their IoU matrix.
struct ImageData {
  std::vector<const EvalTruth*> truths;
  std::vector<const EvalPrediction*> preds;
  std::vector<std::vector<double>> iou;  // [pred][truth]
};

// COCO's AP for one class at one IoU threshold: greedy matching by score, each
// prediction to the best still-free truth of its class; 101-point interpolated precision.
double averagePrecision(const std::map<long, ImageData>& images, int cls, double threshold, bool& has_truth) {
  struct Scored {
    float score;
    bool tp;
  };
  std::vector<Scored> scored;
  int positives = 0;
  for (const auto& [id, im] : images) {
    std::vector<int> truth_of_class;
    for (std::size_t t = 0; t < im.truths.size(); ++t)
      if (im.truths[t]->class_id == cls) {
        truth_of_class.push_back(static_cast<int>(t));
        positives += !im.truths[t]->ignore;
      }
    std::vector<bool> taken(im.truths.size(), false);
    int kept = 0;
    for (std::size_t p = 0; p < im.preds.size() && kept < 100; ++p) {
      if (im.preds[p]->class_id != cls) continue;
      ++kept;
      int best = -1;
      double best_iou = threshold - 1e-10;
      // Prefer a real truth over an ignored one, as COCO does.
      for (int pass = 0; pass < 2 && best < 0; ++pass)
        for (int t : truth_of_class) {
          if (taken[t] || im.truths[t]->ignore != (pass == 1)) continue;
          if (im.iou[p][t] > best_iou) {
            best_iou = im.iou[p][t];
            best = t;
          }
        }
      if (best >= 0) {
        taken[best] = true;
        if (im.truths[best]->ignore) continue;  // neither true nor false positive
      }
      scored.push_back({im.preds[p]->score, best >= 0});
    }
  }
  has_truth = positives > 0;
  if (!positives) return 0;
  std::stable_sort(scored.begin(), scored.end(), [](const Scored& a, const Scored& b) { return a.score > b.score; });
  std::vector<double> precision, recall;
  int tp = 0, fp = 0;
  for (const Scored& s : scored) {
    (s.tp ? tp : fp)++;
    precision.push_back(static_cast<double>(tp) / (tp + fp));
    recall.push_back(static_cast<double>(tp) / positives);
  }
  for (int i = static_cast<int>(precision.size()) - 2; i >= 0; --i) precision[i] = std::max(precision[i], precision[i + 1]);
  double sum = 0;
  for (int r = 0; r <= 100; ++r) {
    const auto it = std::lower_bound(recall.begin(), recall.end(), r / 100.0);
    if (it != recall.end()) sum += precision[it - recall.begin()];
  }
  return sum / 101;
}

}  // namespace

SegmentationReport evaluateSegmentation(const std::vector<EvalTruth>& truths,
                                        const std::vector<EvalPrediction>& predictions, double min_score) {
  SegmentationReport r;
  std::map<long, ImageData> images;
  for (const EvalTruth& t : truths) images[t.image_id].truths.push_back(&t);
  for (const EvalPrediction& p : predictions) images[p.image_id].preds.push_back(&p);
  r.images = static_cast<int>(images.size());
  r.truths = static_cast<int>(truths.size());
  std::vector<int> classes;
  for (auto& [id, im] : images) {
    std::stable_sort(im.preds.begin(), im.preds.end(), [](auto* a, auto* b) { return a->score > b->score; });
    std::vector<std::uint64_t> truth_area;
    for (const EvalTruth* t : im.truths) truth_area.push_back(rleArea(t->mask));
    for (const EvalPrediction* p : im.preds) {
      const std::uint64_t area = rleArea(p->mask);
      std::vector<double> row;
      for (std::size_t t = 0; t < im.truths.size(); ++t) row.push_back(iou(p->mask, im.truths[t]->mask, area, truth_area[t]));
      im.iou.push_back(std::move(row));
    }
    for (const EvalTruth* t : im.truths) classes.push_back(t->class_id);
  }
  std::sort(classes.begin(), classes.end());
  classes.erase(std::unique(classes.begin(), classes.end()), classes.end());

  // The thesis's tool: detected objects (score >= min_score) matched one to one, by
  // score, to the best-overlapping truth of any class at IoU >= 0.5.
  r.occlusion = {{0, 0.1}, {0.1, 0.5}, {0.5, 0.9}, {0.9, 1.0000001}};
  int visible10 = 0, found10 = 0;
  for (auto& [id, im] : images) {
    std::vector<int> match(im.truths.size(), -1);
    std::vector<double> match_iou(im.truths.size(), 0);
    for (std::size_t p = 0; p < im.preds.size(); ++p) {
      if (im.preds[p]->score < min_score) continue;
      ++r.predictions;
      int best = -1;
      double best_iou = 0.5 - 1e-10;
      for (std::size_t t = 0; t < im.truths.size(); ++t)
        if (match[t] < 0 && im.iou[p][t] > best_iou) {
          best_iou = im.iou[p][t];
          best = static_cast<int>(t);
        }
      if (best < 0) continue;
      match[best] = static_cast<int>(p);
      match_iou[best] = best_iou;
      ++r.correct_segmentations;
      r.correct_classes += im.preds[p]->class_id == im.truths[best]->class_id;
    }
    for (std::size_t t = 0; t < im.truths.size(); ++t) {
      const bool found = match[t] >= 0;
      r.matched_truths += found;
      if (im.truths[t]->visible_fraction >= 0.1) {
        ++visible10;
        found10 += found;
      }
      for (OcclusionBin& b : r.occlusion)
        if (im.truths[t]->visible_fraction >= b.lo && im.truths[t]->visible_fraction < b.hi) {
          ++b.objects;
          b.found += found;
          b.mean_iou += found ? match_iou[t] : 0;
        }
    }
  }
  for (OcclusionBin& b : r.occlusion) b.mean_iou = b.found ? b.mean_iou / b.found : 0;
  r.segmentation_accuracy = r.predictions ? static_cast<double>(r.correct_segmentations) / r.predictions : 0;
  r.classification_accuracy = r.correct_segmentations ? static_cast<double>(r.correct_classes) / r.correct_segmentations : 0;
  r.recall = r.truths ? static_cast<double>(r.matched_truths) / r.truths : 0;
  r.recall_visible10 = visible10 ? static_cast<double>(found10) / visible10 : 0;

  // COCO mask AP over the classes that have truths.
  double sum = 0, sum50 = 0, sum75 = 0;
  int counted = 0;
  for (int cls : classes) {
    double ap = 0;
    bool has = false;
    for (int k = 0; k < 10; ++k) {
      const double value = averagePrecision(images, cls, 0.5 + 0.05 * k, has);
      ap += value / 10;
      if (k == 0) r.class_ap50[cls] = value;
      if (k == 5) sum75 += value;
    }
    if (!has) continue;
    r.class_ap[cls] = ap;
    sum += ap;
    sum50 += r.class_ap50[cls];
    ++counted;
  }
  if (counted) {
    r.ap = sum / counted;
    r.ap50 = sum50 / counted;
    r.ap75 = sum75 / counted;
  }
  return r;
}

std::string reportJson(const SegmentationReport& r, const std::map<int, std::string>& names) {
  nlohmann::json classes = nlohmann::json::object();
  for (const auto& [cls, ap] : r.class_ap) {
    const auto it = names.find(cls);
    classes[it != names.end() ? it->second : std::to_string(cls)] = {{"id", cls}, {"ap", ap}, {"ap50", r.class_ap50.at(cls)}};
  }
  nlohmann::json bins = nlohmann::json::array();
  for (const OcclusionBin& b : r.occlusion)
    bins.push_back({{"visible_fraction", {b.lo, std::min(b.hi, 1.0)}}, {"objects", b.objects}, {"found", b.found},
                    {"recall", b.objects ? static_cast<double>(b.found) / b.objects : 0.0}, {"mean_iou", b.mean_iou}});
  const nlohmann::json j = {{"images", r.images},
                            {"ground_truth_objects", r.truths},
                            {"detected_objects", r.predictions},
                            {"correct_segmentations", r.correct_segmentations},
                            {"correct_classes", r.correct_classes},
                            {"segmentation_accuracy", r.segmentation_accuracy},
                            {"classification_accuracy", r.classification_accuracy},
                            {"recall", r.recall},
                            {"recall_visible_fraction_10", r.recall_visible10},
                            {"mask_ap", r.ap},
                            {"mask_ap50", r.ap50},
                            {"mask_ap75", r.ap75},
                            {"classes", classes},
                            {"by_visible_fraction", bins}};
  return j.dump(2) + "\n";
}

std::string reportMarkdown(const SegmentationReport& r, const std::map<int, std::string>& names, const std::string& title) {
  std::ostringstream m;
  char buf[160];
  auto pct = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f %%", 100 * v);
    return std::string(b);
  };
  m << "## " << title << "\n\n| metric | value |\n|---|---|\n";
  m << "| segmentation accuracy (IoU >= 0.5, of " << r.predictions << " detected) | " << pct(r.segmentation_accuracy) << " |\n";
  m << "| classification accuracy (of " << r.correct_segmentations << " correctly segmented) | " << pct(r.classification_accuracy) << " |\n";
  m << "| recall (of " << r.truths << " objects) | " << pct(r.recall) << " |\n";
  m << "| recall, visible fraction >= 10 % | " << pct(r.recall_visible10) << " |\n";
  std::snprintf(buf, sizeof buf, "| mask AP / AP50 / AP75 | %.3f / %.3f / %.3f |\n", r.ap, r.ap50, r.ap75);
  m << buf << "\n| visible fraction | objects | recall | mean IoU |\n|---|---|---|---|\n";
  for (const OcclusionBin& b : r.occlusion) {
    std::snprintf(buf, sizeof buf, "| %.0f–%.0f %% | %d | %s | %.3f |\n", 100 * b.lo, 100 * std::min(b.hi, 1.0), b.objects,
                  pct(b.objects ? static_cast<double>(b.found) / b.objects : 0).c_str(), b.mean_iou);
    m << buf;
  }
  m << "\n| class | AP | AP50 |\n|---|---|---|\n";
  for (const auto& [cls, ap] : r.class_ap) {
    const auto it = names.find(cls);
    std::snprintf(buf, sizeof buf, "| %s | %.3f | %.3f |\n", it != names.end() ? it->second.c_str() : std::to_string(cls).c_str(),
                  ap, r.class_ap50.at(cls));
    m << buf;
  }
  return m.str();
}

}  // namespace pilepick
