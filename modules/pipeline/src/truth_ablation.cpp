#include "pilepick/pipeline/truth_ablation.h"

#include "pilepick/core/error.h"
#include "mask_matching.h"

namespace pilepick {

std::optional<TruthAblation> truthAblationOf(const std::string& segmenter) {
  if (segmenter == "net+true-masks") return TruthAblation{true, false};
  if (segmenter == "net+missed") return TruthAblation{false, true};
  if (segmenter == "net+true-masks+missed") return TruthAblation{true, true};
  return std::nullopt;
}

void applyTruth(Perception& p, TruthAblation ablation) {
  if (!p.frame) throw InputError("--segmenter", "", p.segmenter + " needs a scene: recorded data has no ground truth");
  const auto& objects = p.frame->objects;
  std::vector<const Mask*> truth;
  for (const auto& o : objects) truth.push_back(&o.full);
  std::vector<int> object_of = matchByIou(p.instances, truth);
  std::vector<char> found(objects.size(), 0);
  for (std::size_t k = 0; k < p.instances.size(); ++k) {
    if (object_of[k] < 0) continue;
    found[static_cast<std::size_t>(object_of[k])] = 1;
    if (!ablation.true_masks) continue;
    Instance& inst = p.instances[k];
    inst.full = objects[static_cast<std::size_t>(object_of[k])].full;
    inst.box = boundingBox(inst.full);
    inst.sure = Mask();  // the truth is sure of all of it
  }
  if (ablation.add_missed) {
    for (std::size_t i = 0; i < objects.size(); ++i) {
      if (found[i] || countPixels(p.frame->visibleMask(i)) == 0) continue;
      Instance inst;
      inst.class_id = objects[i].class_id;
      inst.full = objects[i].full;
      inst.box = boundingBox(inst.full);
      p.instances.push_back(std::move(inst));
      object_of.push_back(static_cast<int>(i));
    }
  }
  p.frame_object = std::move(object_of);
}

}  // namespace pilepick
