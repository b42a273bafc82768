#pragma once
/// \file
/// \brief The files `perceive` writes, as text: segments.json, occlusion.json, occlusion.dot.
#include <string>

#include "pilepick/pipeline/perceive_job.h"

namespace pilepick {

/// \brief segments.json: the camera, the occupancy bounds and per segment its class, score,
/// point count, centroid, top, normal, boxes, occluders, occludees and masks (RLE).
std::string encodeSegmentsJson(const Perception& perception);

/// \brief occlusion.json: nodes, edges with their evidence, and the uncovered segments.
std::string encodeOcclusionJson(const Perception& perception);

/// \brief occlusion.dot: the graph for Graphviz.
std::string encodeOcclusionDot(const Perception& perception);

}  // namespace pilepick
