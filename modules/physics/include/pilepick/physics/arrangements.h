#pragma once
/// \file
/// \brief Piles as people leave them, not only as they fall: some objects placed standing,
/// nested in a bowl, mug or cup, stacked on a flat one, or leaning on a wall, before the rest
/// is dropped over them. Bullet settles it all, as any pile.
#include <cstdint>
#include <string>
#include <vector>

#include "pilepick/core/arrangements.h"
#include "pilepick/physics/pile_simulator.h"
#include "pilepick/scene/scene.h"

namespace pilepick {

class Catalog;

/// \brief What arrange() placed, and the classes left to drop.
struct ArrangedPile {
  std::vector<SceneObject> placed;   ///< world poses, none overlapping another or the bin
  std::vector<std::string> to_drop;  ///< the classes not placed, in their drawn order
  int nested = 0, stacked = 0, upright = 0, leaning = 0;  ///< objects placed each way
};

/// \brief Places a share of `classes` as `shares` says, in the bin, from `seed` alone: the same
/// seed gives the same poses. A class that fits no way asked for (no container wide enough,
/// no room left on the floor) is dropped instead.
ArrangedPile arrange(const Bin& bin, const Catalog& catalog, const std::vector<std::string>& classes,
                     const Arrangements& shares, std::uint64_t seed);

/// \brief A pile of `classes` from `seed`: arranged as `shares` says, the rest dropped over
/// it (dropPile); `arranged`, when given, receives what was placed. Without any share, the
/// dropped pile of dropPile alone.
DropReport dropArrangedPile(const Bin& bin, const Catalog& catalog, const std::vector<std::string>& classes,
                            const Arrangements& shares, std::uint64_t seed, ArrangedPile* arranged = nullptr);

}  // namespace pilepick
