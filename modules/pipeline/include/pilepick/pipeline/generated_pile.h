#pragma once
/// \file
/// \brief The generated piles evaluations and benchmarks run on: pile i of a recipe draws
/// everything (classes, drop, camera tilt, target) from (seed, i), so any pile can be made
/// again alone, in any order, on any machine.
#include <cstdint>
#include <string>
#include <vector>

#include "pilepick/core/arrangements.h"
#include "pilepick/core/camera.h"
#include "pilepick/core/frame.h"
#include "pilepick/scene/scene.h"

namespace pilepick {

class Catalog;

/// \brief How a run's piles are made.
struct PileRecipe {
  std::uint64_t seed = 0;
  std::vector<std::string> classes;  ///< drawn from uniformly
  int objects = 12;
  double camera_max_tilt_deg = 0;    ///< the default camera tilted up to this far, towards a random side
  double hidden_target_share = 0;    ///< piles whose target is a class nobody can see, when there is one
  DepthNoise noise;                  ///< the camera's depth noise; each pile draws its own from its seed
  Arrangements arrangements;         ///< objects placed standing, nested, stacked or leaning before the drop
};

/// \brief Pile `index`: its objects arranged and dropped into the reference bin and settled by Bullet,
/// seen by the default camera (tilted as the recipe says, with the recipe's noise).
Scene droppedPile(const PileRecipe& recipe, const Catalog& catalog, int index);

/// \brief The classes of `scene` of which `frame` shows no pixel, in name order.
std::vector<std::string> unseenClasses(const Scene& scene, const Frame& frame);

/// \brief The target of pile `index`, rendered as `frame`: a random object's class, or for
/// the recipe's share of piles a class of which no pixel is seen (when there is one).
std::string pileTarget(const Scene& scene, const Frame& frame, const PileRecipe& recipe, int index);

}  // namespace pilepick
