#pragma once
/// \file
/// \brief The occlusion graph from overlapping full masks and the owners of the overlap.
///
/// For every pair of instances whose full masks overlap, the overlap's pixels vote: each
/// one whose seen surface an instance owns says that instance is in front there. A clear
/// majority gives an edge front -> back. When both own a fair share (a can leaning in a
/// bowl hides part of the bowl and the rim part of the can), the one whose share lies
/// nearer the camera rests on the other; when the two shares lie at about the same depth
/// the edge is marked ambiguous. An edge whose occludee shows its surface more than
/// `ambiguous_gap` in front of the occluder right beside the overlap is dropped: nothing
/// lies under what is nearer the camera.
#include <cstdint>

#include "pilepick/core/image.h"
#include "pilepick/core/instances.h"
#include "pilepick/core/occlusion_graph.h"

namespace pilepick {

/// \brief Thresholds that turn overlap votes into edges.
struct OcclusionConfig {
  int min_front_px = 10;          ///< owned overlap pixels needed for any edge
  double mutual_fraction = 0.2;   ///< minority share above which an overlap counts as mutual
  double ambiguous_gap = 0.01;    ///< metres between the shares' depths below which a mutual overlap stays ambiguous
  int gap_margin_px = 8;          ///< how far around the overlap the occludee's surface is looked for
  /// Pixels shaved off every full mask before the vote: a learned mask that spills a few
  /// pixels onto its neighbour's surface must not read as that neighbour covering it.
  /// 0 for exact masks (ground truth), a few pixels for predicted ones.
  int mask_margin_px = 0;
};

/// \brief The graph over `instances` (indices as given). `owners` holds instance index + 1
/// of the surface seen per pixel (assignSurfaces, or the renderer's visible map for the
/// ground truth), `depth` is Z-depth in metres, NaN = no return.
OcclusionGraph buildOcclusionGraph(const Image<float>& depth, const Instances& instances,
                                   const Image<std::uint16_t>& owners, const OcclusionConfig& config = {});

}  // namespace pilepick
