#include "pilepick/pipeline/truth_ablation.h"

#include "pilepick/core/error.h"
#include "mask_matching.h"

namespace pilepick {

namespace {

const std::vector<std::pair<std::string, TruthAblation>>& ablations() {
  static const std::vector<std::pair<std::string, TruthAblation>> table{
      {"net+true-masks", {true, false}}, {"net+missed", {false, true}}, {"net+true-masks+missed", {true, true}}};
  return table;
}

}  // namespace

std::optional<TruthAblation> truthAblationOf(const std::string& segmenter) {
  for (const auto& [name, ablation] : ablations())
    if (name == segmenter) return ablation;
  return std::nullopt;
}

const std::vector<std::string>& truthAblationNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& entry : ablations()) out.push_back(entry.first);
    return out;
  }();
  return names;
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
