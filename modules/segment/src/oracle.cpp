#include "pilepick/segment/segmenter.h"

namespace pilepick {

Instances oracleInstances(const Frame& frame) {
  Instances out;
  for (std::size_t i = 0; i < frame.objects.size(); ++i) {
    Instance inst;
    inst.visible = frame.visibleMask(i);
    if (countPixels(inst.visible) == 0) continue;  // a camera sees nothing of it
    inst.class_id = frame.objects[i].class_id;
    inst.score = 1.f;
    inst.full = frame.objects[i].full;
    inst.box = boundingBox(inst.full);
    out.push_back(std::move(inst));
  }
  return out;
}

}  // namespace pilepick
