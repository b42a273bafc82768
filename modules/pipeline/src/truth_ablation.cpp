#include "pilepick/pipeline/truth_ablation.h"

#include "pilepick/core/error.h"
#include "mask_matching.h"

namespace pilepick {

namespace {

const std::vector<std::pair<std::string, TruthAblation>>& ablations() {
  static const std::vector<std::pair<std::string, TruthAblation>> table{
      {"net+true-masks", {true, false, false, false}},
      {"net+missed", {false, true, false, false}},
      {"net+true-masks+missed", {true, true, false, false}},
      {"net+true-seen", {false, false, true, false}},
      {"net+true-hidden", {false, false, false, true}}};
  return table;
}

/// The mask that takes `truth` where `take_truth` holds and `net` elsewhere; the sure part
/// keeps the net's where the net's mask stays and all of the truth's.
void splice(Instance& inst, const Mask& truth, const std::vector<char>& take_truth) {
  const bool had_sure = !inst.sure.empty();
  for (std::size_t p = 0; p < truth.data.size(); ++p) {
    if (!take_truth[p]) continue;
    inst.full.data[p] = truth.data[p];
    if (had_sure) inst.sure.data[p] = truth.data[p];
  }
  inst.box = boundingBox(inst.full);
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
    Instance& inst = p.instances[k];
    if (ablation.true_seen || ablation.true_hidden) {
      const auto o = static_cast<std::uint16_t>(object_of[k] + 1);
      // Pixels where another object is seen: there the object, if anywhere, is hidden.
      const auto& seen = p.frame->visible.data;
      std::vector<char> take(seen.size());
      for (std::size_t q = 0; q < seen.size(); ++q)
        take[q] = (seen[q] != 0 && seen[q] != o) == ablation.true_hidden;
      splice(inst, objects[static_cast<std::size_t>(object_of[k])].full, take);
      continue;
    }
    if (!ablation.true_masks) continue;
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
