#pragma once
// Which true object a predicted instance stands for: full masks overlapping with IoU >= 0.5,
// matched one to one, best score first (as COCO matches detections).
#include <algorithm>
#include <vector>

#include "pilepick/core/instances.h"

namespace pilepick {

inline double maskIou(const Mask& a, const Mask& b) {
  std::size_t inter = 0, uni = 0;
  for (std::size_t p = 0; p < a.pixels(); ++p) {
    inter += a.data[p] && b.data[p];
    uni += a.data[p] || b.data[p];
  }
  return uni ? static_cast<double>(inter) / uni : 0.0;
}

/// For each predicted instance, the index of its true mask in `truth`, or -1.
inline std::vector<int> matchByIou(const Instances& predicted, const std::vector<const Mask*>& truth) {
  std::vector<int> order(predicted.size()), match(predicted.size(), -1);
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return predicted[a].score > predicted[b].score; });
  std::vector<char> taken(truth.size(), 0);
  for (const int k : order) {
    double best = 0.5;
    int best_t = -1;
    for (std::size_t t = 0; t < truth.size(); ++t) {
      if (taken[t]) continue;
      const double iou = maskIou(predicted[k].full, *truth[t]);
      if (iou >= best) {
        best = iou;
        best_t = static_cast<int>(t);
      }
    }
    if (best_t >= 0) {
      match[k] = best_t;
      taken[best_t] = 1;
    }
  }
  return match;
}

}  // namespace pilepick
