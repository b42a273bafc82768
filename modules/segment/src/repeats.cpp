#include <algorithm>

#include "mask_overlap.h"
#include "pilepick/segment/segmenter.h"

namespace pilepick {
namespace {

float maskIou(const Instance& a, const Instance& b, std::size_t area_a, std::size_t area_b) {
  const std::size_t inter = fullMaskOverlap(a, b);
  const std::size_t uni = area_a + area_b - inter;
  return uni ? static_cast<float>(inter) / static_cast<float>(uni) : 0.f;
}

}  // namespace

Instances withoutRepeats(Instances strongest_first, float max_iou) {
  Instances kept;
  std::vector<std::size_t> areas;
  for (auto& inst : strongest_first) {
    if (inst.box.width <= 0) inst.box = boundingBox(inst.full);
    const std::size_t area = countPixels(inst.full);
    bool repeats = false;
    for (std::size_t k = 0; k < kept.size() && !repeats; ++k) repeats = maskIou(inst, kept[k], area, areas[k]) > max_iou;
    if (repeats) continue;
    kept.push_back(std::move(inst));
    areas.push_back(area);
  }
  return kept;
}

Instances wantedFirst(Instances strongest_first, int wanted_class, float below) {
  std::stable_partition(strongest_first.begin(), strongest_first.end(),
                        [&](const Instance& i) { return i.class_id == wanted_class || i.score >= below; });
  return strongest_first;
}

}  // namespace pilepick
