#pragma once
/// \file
/// \brief Who covers whom: an edge A -> B where A hides part of B's full mask.
#include <vector>

namespace pilepick {

/// \brief One covering relation between two segments, with the evidence for it.
struct OcclusionEdge {
  int occluder = -1;         ///< segment index of the object in front
  int occludee = -1;         ///< segment index of the object partly hidden
  int overlap_px = 0;        ///< pixels where both full masks overlap
  int occluder_front_px = 0; ///< overlap pixels whose seen surface belongs to the occluder
  int occludee_front_px = 0; ///< overlap pixels whose seen surface belongs to the occludee
  double depth_gap = 0;      ///< metres the occludee's surface lies behind the occluder's near the overlap
  bool ambiguous = false;    ///< the evidence does not settle the direction
};

/// \brief The occlusion graph of one view over `size` segments.
struct OcclusionGraph {
  int size = 0;
  std::vector<OcclusionEdge> edges;

  /// \brief Segments with an edge into `i` (they cover it).
  std::vector<int> occluders(int i) const {
    std::vector<int> out;
    for (const auto& e : edges)
      if (e.occludee == i) out.push_back(e.occluder);
    return out;
  }
  /// \brief Segments that `i` covers.
  std::vector<int> occludees(int i) const {
    std::vector<int> out;
    for (const auto& e : edges)
      if (e.occluder == i) out.push_back(e.occludee);
    return out;
  }
  /// \brief True when nothing covers `i`: it lies on top of the pile.
  bool uncovered(int i) const {
    for (const auto& e : edges)
      if (e.occludee == i) return false;
    return true;
  }
};

}  // namespace pilepick
