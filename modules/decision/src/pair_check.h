#pragma once
// One candidate blocking pair, measured once: what the thresholds and a learned judge of
// blocking.cpp both look at (the judge's own measurements of it: pair_features.h).
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "footprint.h"
#include "pilepick/core/occlusion_graph.h"
#include "pilepick/core/segments.h"
#include "pilepick/decision/blocking.h"

namespace pilepick::pair_check {

// Everything known about "j must go before i", measured once, judged by thresholds or a model.
struct PairCheck {
  const OcclusionEdge* occlusion = nullptr;  // j covers i in the graph
  const OcclusionEdge* reverse = nullptr;    // i covers j
  // Seen points of j over i's full-box footprint: none means j only hides i's side in the
  // image (a taller neighbour, seen at a slant), and lifting i does not move it. -1: unknown.
  int over_points = -1;
  double over_rise = 0;      // median height of those points above i's top (m)
  double over_rise_low = 0, over_rise_high = 0;  // their 10th and 90th percentiles (m)
  int corridor_points = 0;   // seen points of j above i's top inside its corridor
  double box_overlap = 0;    // j's full-box footprint over i's corridor, of the smaller one
  double box_rise = 0;       // how far j's full box rises above the corridor floor (m)
  bool box_valid = false;
  bool box_trusted = false;  // not under i by the graph
  double height_above = 0;   // j's top above the corridor's base (m)
  // j's fitted shape reaches above i's, or up beside it within kShapesNear; measured only
  // when nothing else makes the pair a candidate.
  bool shapes_near = false;

  // Worth a learned judge's look: any evidence at all that the two touch from above.
  bool candidate() const {
    return occlusion || reverse || corridor_points > 0 || (box_valid && box_overlap > 0) || shapes_near;
  }
};

// How near (m) one fitted shape may come beside another, at its top's height, and still be
// worth the judge's look.
constexpr double kShapesNear = 0.015;
// One fitted shape above another: the truth's own 2 mm, a shape beside the other counted as
// up at its height within 1 cm of its top.
constexpr double kShapeMargin = 0.002;
constexpr double kShapeElevated = 0.01;

inline double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

// The lift corridor: the blocked segment's footprint extruded upwards above its top. A
// segment nothing of which is seen has no top of its own: whatever is seen over its
// footprint lies on it, so its corridor starts at the bottom of its full box.
struct Corridor {
  footprint::Polygon area;
  double area_m2 = 0;
  double base = 0, floor = 0;
};

Corridor corridorOf(const Segment& t, const BlockingParams& params);

// The pair "j must go before i", measured against i's corridor.
PairCheck checkPair(int j, int i, const Segments& segments, const OcclusionGraph& graph, const Corridor& corridor,
                    const BlockingParams& params);

// What the judge measures of one segment alone, measured once for all its pairs.
struct Alone {
  std::size_t full_px = 0;               // full-mask pixels
  double lowest_seen = 0;                // world z of its lowest seen point; +inf when nothing is seen
  double standing = 0;                   // how high its top stands over the bottom of its full box
  std::array<double, 3> class_sides{};   // its class's size, shortest first; zeros when not listed
};
std::vector<Alone> measureAlone(const Segments& segments, const BlockingParams& params);

// Throw std::invalid_argument when a graph edge, or segment i, names no segment.
void checkIndices(const Segments& segments, const OcclusionGraph& graph);
void checkTarget(int i, const Segments& segments, const OcclusionGraph& graph);

}  // namespace pilepick::pair_check
