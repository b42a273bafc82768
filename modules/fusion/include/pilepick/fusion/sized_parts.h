#pragma once
/// \file
/// \brief Drops the parts of an owner map that cannot belong to their object for its size.
///
/// A full mask that spills past its object onto a surface no other mask covers makes
/// that surface its own (a soda can's mask over the side of a tall box beside it). Such a
/// spill is a separate part of what the object is seen to own: no continuous surface
/// joins it to the rest. Parts are kept largest first while everything kept still fits
/// within the object's size; the others lose their owner.
#include <cstdint>
#include <map>

#include <Eigen/Core>

#include "pilepick/core/image.h"
#include "pilepick/core/instances.h"

namespace pilepick {

/// \brief Thresholds of the part test.
struct SizedPartsConfig {
  double max_gap = 0.02;  ///< metres between 4-neighbours of one part
  double slack = 0.01;    ///< metres allowed beyond the size's diagonal
  int samples = 256;      ///< points per part the distance test uses at most
};

/// \brief Clears, in `owners` (instance index + 1 per pixel), every part of instance i
/// (pixels joined through 4-neighbours whose points of the organized camera-frame `cloud`
/// lie within `max_gap`) that would make what i owns wider than the diagonal of
/// `class_size[instances[i].class_id]` plus `slack`: parts are taken largest first, the
/// largest always kept. Instances of a class without a size keep everything. Returns how
/// many pixels lost their owner. Throws std::invalid_argument when the sizes differ.
std::size_t dropOversizedParts(Image<std::uint16_t>& owners, const Image<float>& cloud, const Instances& instances,
                               const std::map<int, Eigen::Vector3d>& class_size, const SizedPartsConfig& config = {});

}  // namespace pilepick
