#pragma once
/// \file
/// \brief The occlusion graph drawn over an image: an arrow from each occluder to what it
/// covers, so a person sees at a glance who lies on whom.
#include <vector>

#include "pilepick/core/image.h"
#include "pilepick/core/occlusion_graph.h"
#include "pilepick/viz/overlay.h"

namespace pilepick {

/// \brief drawOverlay's picture plus, for every edge, a white arrow from the occluder's
/// label to the occludee's (grey when the edge is ambiguous); the graph's indices are
/// indices into `instances`.
Image<std::uint8_t> drawOcclusionGraph(const Image<std::uint8_t>& rgb, const std::vector<OverlayInstance>& instances,
                                       const OcclusionGraph& graph);

}  // namespace pilepick
