#pragma once
/// \file
/// \brief What the decision-maker hands to planning: the next action (grasp, sweep or
/// nothing), the whole picking order, and the evidence behind both. Plain fields only, so
/// any stage can read or serialise a decision without depending on the decision module.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "pilepick/core/tool.h"

namespace pilepick {

/// \brief One grasp considered for a segment, kept whether it was accepted or not so a
/// person can see why the chosen one won: the jaws from above, or the suction cup along a
/// face's normal.
struct GraspCandidate {
  int segment = -1;              ///< segment index it grasps
  Tool tool = Tool::Jaws;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< world_T_tcp (see GripperModel)
  double opening = 0;            ///< jaw opening to command: width + margin (m); 0 for suction
  double width = 0;              ///< measured width of the object between the jaws (m); suction: the cup's
  double depth = 0;              ///< how far the fingertips reach below the local top (m)
  double angle = 0;              ///< closing axis turned this much from the narrow PCA axis (rad)
  double score = 0;              ///< weighted mean of the four terms below, 0..1; 0 when rejected
  double width_margin = 0;       ///< 0..1: spare opening, (max_opening - opening) / max_opening; suction: flatness to spare
  double alignment = 0;          ///< 0..1: closing axis across the narrow side; suction: approach near vertical
  double clearance = 0;          ///< 0..1: free room around the fingers
  double centrality = 0;         ///< 0..1: closeness to the segment's centroid
  bool feasible = false;         ///< fits the gripper and collides with nothing
  std::string rejection;         ///< "kind: details" when not feasible, else empty
  std::vector<int> colliders;    ///< segments in the gripper's way when rejected for that, ascending
  /// \brief The same grasp tried on the fitted shapes: "holds", why it would not, or empty
  /// when it was not tried there.
  std::string on_fitted_shapes;
};

/// \brief The kinds of next action.
enum class ActionKind { None, Grasp, Sweep };

/// \brief "none", "grasp" or "sweep".
inline const char* toString(ActionKind k) {
  return k == ActionKind::Grasp ? "grasp" : k == ActionKind::Sweep ? "sweep" : "none";
}

/// \brief Pick up one segment.
struct GraspAction {
  int segment = -1;                                        ///< segment index to pick
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< best candidate's world_T_tcp
  double opening = 0;                                      ///< best candidate's opening (m)
  std::vector<GraspCandidate> candidates;                  ///< all, feasible first, best first
  Tool tool = Tool::Jaws;                                  ///< best candidate's tool
};

/// \brief Push through the pile with the closed gripper along a straight line, or, as a
/// drag, press the closed fingertips on an object's top and move it along the line: the way
/// to take an object off a wall no finger fits beside.
struct SweepAction {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();      ///< fingertips at the start (world)
  Eigen::Vector3d end = Eigen::Vector3d::Zero();        ///< fingertips at the end (world)
  double height = 0;                                    ///< fingertips above the bin floor (m)
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX(); ///< unit, start to end (world)
  bool drag = false;                                    ///< pressing on an object's top
};

/// \brief The next action: `grasp` is valid when kind == Grasp, `sweep` when kind == Sweep.
struct Action {
  ActionKind kind = ActionKind::None;
  GraspAction grasp;
  SweepAction sweep;
  std::string reason;  ///< why this action, or for None why there is nothing to do
};

/// \brief Why one segment must be removed before another can be lifted straight up.
enum class BlockReason {
  Occlusion,  ///< the occlusion graph says the blocker covers it
  Corridor    ///< the blocker intrudes into its vertical lift corridor
};

/// \brief "occlusion" or "corridor".
inline const char* toString(BlockReason r) { return r == BlockReason::Occlusion ? "occlusion" : "corridor"; }

/// \brief One edge of a blocking relation: `blocker` must go before `blocked`.
struct BlockingEdge {
  int blocker = -1;
  int blocked = -1;
  BlockReason reason = BlockReason::Occlusion;
  // Occlusion evidence, copied from the OcclusionEdge.
  int overlap_px = 0;          ///< pixels where both full masks overlap
  int blocker_front_px = 0;    ///< of those, pixels whose seen surface is the blocker's
  double depth_gap = 0;        ///< metres the blocked surface lies behind the blocker's
  bool ambiguous = false;      ///< the occlusion evidence does not settle the direction
  // Corridor evidence.
  int corridor_points = 0;     ///< blocker's visible points inside the corridor
  double corridor_overlap = 0; ///< blocker's full-box footprint overlap / the smaller footprint
  double height_above = 0;     ///< how far the blocker's top rises above the blocked one's (m)
  double strength = 0;         ///< 0..1 within its kind; the weakest edge of a cycle is dropped
  bool cycle_broken = false;   ///< dropped to break a cycle: no longer orders the picks
  std::string evidence;        ///< one line for people
};

/// \brief One place where a target that nobody sees may be hidden: under a segment.
struct HidingPlace {
  int segment = -1;                                  ///< the segment that may hide it
  double probability = 0;                            ///< normalised over all places
  double volume = 0;                                 ///< hidden under it: footprint area x (top - min thickness) (m^3)
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< footprint centre (world)
  std::string evidence;
};

/// \brief One segment of the target class, as the target chooser ranked it.
struct TargetInstance {
  int segment = -1;
  double score = 0;            ///< segmenter score
  double hidden_fraction = 0;
  double rank = 0;             ///< score * (1 - hidden_fraction): higher is chosen
};

/// \brief A segment as a candidate for the next pick, as a learned blocking judge weighs it.
struct PickOdds {
  int segment = -1;
  double free = 1;    ///< P(nothing lies on it)
  double useful = 0;  ///< P(it is a target or blocks one)
  double right = 0;   ///< P(taking it is right): free x useful, or the judge's pick ranker's
  std::vector<double> features;  ///< what a pick ranker weighs (pickFeatureNames)
};

/// \brief Everything the decision-maker concluded for one frame and one target class.
struct Decision {
  int target_class_id = 0;
  std::string target_class_name;
  int target = -1;                          ///< chosen target segment; -1 when not seen
  std::vector<TargetInstance> instances;    ///< segments of the target class, best first
  std::vector<int> blockers;                ///< segments that must go before the target
  std::vector<BlockingEdge> blocking;       ///< the target's blocking sub-graph
  std::vector<int> order;                   ///< long-term: picks that clear the target, target last
  Action action;                            ///< short-term: the next action
  /// \brief The object the short-term decision names to take next: the one grasped, or, when
  /// the gripper finds no grasp for it, the one the rules still name (the target when
  /// nothing blocks it, else the preferred unblocked blocker); -1 when it sweeps or none is free.
  int next_object = -1;
  std::vector<HidingPlace> hiding_places;   ///< when the target is not seen, most probable first
  std::vector<PickOdds> likely_picks;       ///< with a learned judge: every candidate pick, in the order tried
  std::vector<std::string> evidence;        ///< the reasoning, one line per step
};

}  // namespace pilepick
