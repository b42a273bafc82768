#pragma once
/// \file
/// \brief Reading a folder `perceive` wrote back into segments, graph and occupancy, so
/// that `decide` can work on perception made earlier or elsewhere.
#include <optional>
#include <string>

#include "pilepick/core/camera.h"
#include "pilepick/core/image.h"
#include "pilepick/core/occlusion_graph.h"
#include "pilepick/core/segments.h"
#include "pilepick/occupancy/occupancy_map.h"
#include "pilepick/scene/scene.h"

namespace pilepick {

/// \brief What a perception folder holds.
struct PerceptionFolder {
  std::string segmenter;  ///< what made the masks (oracle, net, cluster); empty when not recorded
  std::string target;       ///< the class perception looked for (`perceive --target`); empty: none
  std::string second_look;  ///< what looking for it found (Perception::second_look)
  CameraModel camera;
  std::optional<Bin> bin;
  Segments segments;
  OcclusionGraph graph;
  Image<std::uint8_t> rgb;  ///< from cloud.pcd; empty when it has no colour
  Image<float> depth;       ///< Z-depth of cloud.pcd (NaN: no return); empty without one
  std::optional<OccupancyMap> occupancy;
};

/// \brief Reads segments.json, occlusion.json, segments.pcd, occupancy.bt and cloud.pcd of
/// `dir`. Throws InputError naming the file and field when one is missing or does not fit
/// the others (mask sizes against the camera, labels and edges against the segments).
PerceptionFolder readPerceptionFolder(const std::string& dir);

}  // namespace pilepick
