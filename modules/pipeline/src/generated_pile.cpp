#include "pilepick/pipeline/generated_pile.h"

#include <set>

#include "pilepick/core/random.h"
#include "pilepick/physics/arrangements.h"
#include "pilepick/scene/catalog.h"

namespace pilepick {

Scene droppedPile(const PileRecipe& r, const Catalog& catalog, int index) {
  const std::uint64_t seed = seedFor(r.seed, static_cast<std::uint64_t>(index));
  Scene dropped;
  dropped.objects = dropArrangedPile(dropped.bin, catalog, drawClasses(r.classes, r.objects, seed), r.arrangements, seed).objects;
  dropped.seed = static_cast<unsigned>(seed);
  dropped.camera = defaultCamera(dropped.bin);
  if (r.camera_max_tilt_deg > 0) {
    Rng rng(seedFor(seed, 0xca3e));
    const double distance = (dropped.bin.pose.inverse() * dropped.camera.pose.translation()).norm();
    dropped.camera = tiltedCamera(dropped.camera, dropped.bin, distance, randomTilt(r.camera_max_tilt_deg, rng));
  }
  dropped.camera.noise = r.noise;
  dropped.camera.noise.seed = static_cast<unsigned>(seedFor(seed, 0x401e));
  return dropped;
}

std::vector<std::string> unseenClasses(const Scene& scene, const Frame& frame) {
  std::set<std::string> seen, hidden;
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    (countPixels(frame.visibleMask(i)) > 0 ? seen : hidden).insert(scene.objects[i].class_name);
  std::vector<std::string> unseen;
  for (const auto& c : hidden)
    if (!seen.count(c)) unseen.push_back(c);
  return unseen;
}

std::string pileTarget(const Scene& scene, const Frame& frame, const PileRecipe& r, int index) {
  const std::uint64_t seed = seedFor(r.seed, static_cast<std::uint64_t>(index));
  Rng rng(seedFor(seed, 0x7a26));
  const std::vector<std::string> unseen = unseenClasses(scene, frame);
  if (!unseen.empty() && rng.uniform() < r.hidden_target_share) return unseen[rng.below(unseen.size())];
  return scene.objects[rng.below(scene.objects.size())].class_name;
}

}  // namespace pilepick
