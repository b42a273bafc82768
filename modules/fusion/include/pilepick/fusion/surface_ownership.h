#pragma once
/// \file
/// \brief Who owns the surface seen at each pixel when full (amodal) masks overlap.
///
/// Where one full mask covers a pixel and is sure of it, its object owns the surface seen
/// there; where only the unsure edge of a mask covers it (a learned mask cut low, to reach
/// under occluders), only if a flood from the object's own surface gets there without a
/// crease, so the edge that spills onto an undetected neighbour does not take its surface. Where
/// several overlap, the surface belongs to the object it continues: ownership grows from
/// each object's uncontested pixels through depth-continuous neighbours, a bottleneck
/// Dijkstra flood whose step cost is how far the depth leaves the surface extrapolated
/// behind the step, so floods run along smooth surfaces and stop at the crease where two
/// objects meet. Occluding contours seed as well: where a full mask's edge sits on a step
/// away from the camera, the surface inside is that object's, which lets an object lying
/// wholly inside others' silhouettes own what is seen of it. A flood that meets a step
/// towards the camera learns that something lies in front of its object there; overlap regions no flood can
/// reach go to the one candidate not known to lie behind them. Where the evidence does
/// not settle it, the pixel keeps no owner.
#include <cstdint>

#include "pilepick/core/image.h"
#include "pilepick/core/instances.h"

namespace pilepick {

/// \brief Thresholds of the ownership flood.
struct OwnershipConfig {
  double max_step = 0.010;  ///< metres between 4-neighbours on one continuous surface
  /// Metres a step may bend away from the surface behind it into a pixel only the unsure
  /// edge of one full mask covers (see Instance::sure).
  double fringe_bend = 0.003;
};

/// \brief Owner map: instance index + 1 of the object whose surface is seen at each pixel,
/// 0 where no instance covers it, there is no return, or the evidence is missing.
/// Visible masks, when instances carry them, are taken as given. Masks must be
/// depth-sized (std::invalid_argument otherwise).
Image<std::uint16_t> assignSurfaces(const Image<float>& depth, const Instances& instances,
                                    const OwnershipConfig& config = {});

}  // namespace pilepick
