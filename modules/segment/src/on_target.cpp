#include "mask_overlap.h"
#include "pilepick/segment/segmenter.h"

namespace pilepick {

Instances faintOnTarget(const Instances& kept, const Instance& target, Instances fainter, float below, float min_inside,
                        float max_iou) {
  std::vector<std::size_t> kept_area;
  for (const Instance& k : kept) kept_area.push_back(countPixels(k.full));
  const std::size_t target_area = countPixels(target.full);
  Instances out;
  for (Instance& f : fainter) {
    if (!(f.score < below)) continue;
    const std::size_t area = countPixels(f.full);
    if (area == 0 || target_area == 0) continue;
    if (static_cast<double>(fullMaskOverlap(f, target)) < min_inside * static_cast<double>(area)) continue;
    bool repeats = false;
    for (std::size_t k = 0; k < kept.size() && !repeats; ++k) {
      const std::size_t inter = fullMaskOverlap(f, kept[k]);
      repeats = static_cast<double>(inter) > max_iou * static_cast<double>(area + kept_area[k] - inter);
    }
    if (!repeats) out.push_back(std::move(f));
  }
  return out;
}

}  // namespace pilepick
