#include <algorithm>

#include "pilepick/segment/segmenter.h"

namespace pilepick {
namespace {

// IoU of two full masks, counted over the overlap of their boxes only.
float maskIou(const Instance& a, const Instance& b, std::size_t area_a, std::size_t area_b) {
  const int x0 = std::max(a.box.x, b.box.x), x1 = std::min(a.box.x + a.box.width, b.box.x + b.box.width);
  const int y0 = std::max(a.box.y, b.box.y), y1 = std::min(a.box.y + a.box.height, b.box.y + b.box.height);
  if (x0 >= x1 || y0 >= y1) return 0.f;
  std::size_t inter = 0;
  for (int v = y0; v < y1; ++v)
    for (int u = x0; u < x1; ++u) inter += a.full.at(u, v) && b.full.at(u, v);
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
