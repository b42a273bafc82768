#pragma once
/// \file
/// \brief Which segments must be removed before a target can be lifted straight up: those
/// covering it (occlusion graph, transitively) and those intruding into its lift corridor.
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pilepick/core/action.h"
#include "pilepick/core/occlusion_graph.h"
#include "pilepick/core/segments.h"

namespace pilepick {

class BlockingModel;
struct GraspWays;
struct ShapeFits;

/// \brief Thresholds of the lift-corridor test.
struct BlockingParams {
  /// \brief A point or box must rise this far above the blocked segment's top to intrude
  /// (depth noise on a flat top would otherwise make neighbours intrude).
  double height_tolerance = 0.005;
  /// \brief The corridor is the full-box footprint grown by this much on every side (m).
  double corridor_margin = 0.0;
  /// \brief Visible points inside the corridor that make an intrusion ...
  int min_corridor_points = 10;
  /// \brief ... and the fraction of the intruder's points they must be, so the edge of a
  /// tall neighbour grazing an over-wide amodal footprint does not count.
  double min_corridor_fraction = 0.05;
  /// \brief Full-box footprint overlap, as a fraction of the smaller footprint, that makes an
  /// intrusion when the intruder's full box rises above the blocked segment's top.
  double min_box_overlap = 0.2;
  /// \brief An occlusion edge blocks only when at least this many of the occluder's visible
  /// points lie over the occludee's full-box footprint grown by `over_margin` (m).
  int min_over_points = 5;
  double over_margin = 0.0;
  /// \brief When set, a learned model decides which candidate pairs block instead of the
  /// `min_*` thresholds above: a pair blocks when its probability reaches `min_probability`.
  const BlockingModel* model = nullptr;
  double min_probability = 0.5;
  /// \brief The next pick is the one most free of blockers and most surely useful, ranked
  /// by P(free) x P(useful) ^ this. A chain's probability multiplies its pairs as if they were
  /// independent, and pairs seen in the same overlaps are not: a root keeps a long chain
  /// from losing to a shorter, less sure one (1: rank by the joint probability). A judge
  /// file may carry its own (BlockingModel::usefulExponent), which decisionParams takes.
  double useful_exponent = 0.5;
  /// \brief Per class id, the size of its objects (any order), for the judge: what can reach
  /// over an object depends on what each of the two is. A class not listed gives zeros.
  std::map<int, Eigen::Vector3d> class_size;
  /// \brief What stands in the way of each segment's grasps (graspWays of the same
  /// segments), for the judge; null gives zeros and says so in the features, except in
  /// DecisionMaker::decide, which computes them itself when null.
  const GraspWays* grasp_ways = nullptr;
  /// \brief The class meshes fitted to the same segments (ShapeFitter::fitAll), for the
  /// judge; null gives zeros and says so in the features.
  const ShapeFits* shape_fits = nullptr;
};

/// \brief One candidate "blocker must go before blocked" pair with the evidence a learned
/// model weighs: any pair with an occlusion edge either way, a seen point of the blocker in
/// the blocked segment's lift corridor, or overlapping full-box footprints.
struct BlockingPair {
  int blocker = -1;
  int blocked = -1;
  std::vector<double> features;  ///< in the order of blockingFeatureNames()
};

/// \brief The names of BlockingPair::features, in order.
const std::vector<std::string>& blockingFeatureNames();

/// \brief The version of what the names of blockingFeatureNames() mean. A judge file carries
/// the version it was trained under and is refused under another, since a measurement may
/// change its meaning and keep its name. Raised when one does; a measurement added needs no
/// new version, since a judge picks its inputs by name (BlockingModel::readFrom).
constexpr int kBlockingFeatureSchema = 1;

/// \brief Every candidate pair of the frame, by blocked segment, then blocker. Throws
/// std::invalid_argument when a graph edge names no segment.
std::vector<BlockingPair> blockingCandidates(const Segments& segments, const OcclusionGraph& graph,
                                             const BlockingParams& params = {});

/// \brief The blocking sub-graph of one target: every segment that must go before it, each
/// edge with its reason. Cycles are broken when it is built: the weakest edge of each cycle
/// (ambiguous occlusion < corridor < occlusion, then by strength, then by indices) is kept
/// but marked `cycle_broken`, and segments that then no longer block the target drop out.
class BlockingRelation {
public:
  /// \brief Builds the relation for `target`. Throws std::invalid_argument when the target
  /// or a graph edge names no segment.
  BlockingRelation(int target, const Segments& segments, const OcclusionGraph& graph,
                   const BlockingParams& params = {});

  /// \brief The segment whose blockers this relation holds.
  int target() const { return target_; }
  /// \brief Segments that must go before the target (ascending index).
  const std::vector<int>& blockers() const { return blockers_; }
  /// \brief All edges among the target and its blockers, including cycle-broken ones.
  const std::vector<BlockingEdge>& edges() const { return edges_; }
  /// \brief One line per broken cycle.
  const std::vector<std::string>& cycleNotes() const { return cycle_notes_; }
  /// \brief Segments with an active (not cycle-broken) edge into `i`, ascending.
  std::vector<int> blockersOf(int i) const;
  /// \brief True when no active edge leads into `i`.
  bool unblocked(int i) const { return blockersOf(i).empty(); }
  /// \brief Fewest active edges from `i` to the target: 1 = blocks it directly; 0 for the
  /// target itself, -1 when `i` does not block it.
  int stepsToTarget(int i) const;
  /// \brief Target pixels hidden by `i` (the overlap of its occlusion edge into the target), 0
  /// when it blocks only through others or through the corridor.
  int occludedTargetPx(int i) const;

private:
  int target_;
  std::vector<int> blockers_;
  std::vector<BlockingEdge> edges_;
  std::vector<std::string> cycle_notes_;
};

/// \brief The edges into segment `i`: occlusion edges of the graph (ambiguous ones included:
/// when unsure, removing one object too many is safer than lifting through one) and
/// corridor intrusions by any other segment. The corridor starts at `i`'s top, or, when
/// nothing of `i` is seen, at the bottom of its full box. With `params.model`: the candidate
/// pairs the model accepts, as their occlusion edge, or as a corridor edge when the graph
/// has none; each edge's strength is the probability. Throws std::invalid_argument on bad
/// indices.
std::vector<BlockingEdge> blockingEdgesInto(int i, const Segments& segments, const OcclusionGraph& graph,
                                            const BlockingParams& params = {});

/// \brief Height of a segment's top: its highest visible point, or the top of its full box
/// when nothing of it is visible.
double topHeight(const Segment& s);

}  // namespace pilepick
