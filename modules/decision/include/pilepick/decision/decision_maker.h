#pragma once
/// \file
/// \brief The decision-maker: for a target class and what perception found, the next action
/// (short-term: grasp the target, grasp what blocks it, or sweep) and the whole picking order
/// (long-term). After the rule-based decision-maker of the thesis this project starts from.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pilepick/core/action.h"
#include "pilepick/core/gripper.h"
#include "pilepick/core/occlusion_graph.h"
#include "pilepick/core/occupancy_query.h"
#include "pilepick/core/segments.h"
#include "pilepick/decision/bin_geometry.h"
#include "pilepick/decision/blocking.h"
#include "pilepick/decision/fitted_grasps.h"
#include "pilepick/decision/grasp_estimator.h"
#include "pilepick/decision/sweep_estimator.h"

namespace pilepick {

/// \brief The class to fetch. A segment is of the class when its class_id equals `class_id`
/// (> 0), or, when class_id is 0, when its class_name equals `class_name`.
struct TargetSpec {
  int class_id = 0;
  std::string class_name;
  /// \brief Bounding-box size of the class (m, any order), from the catalog; needed only to
  /// estimate where a target nobody sees may hide.
  Eigen::Vector3d dimensions = Eigen::Vector3d::Zero();
};

/// \brief All thresholds of the decision.
struct DecisionParams {
  double min_target_score = 0.0;  ///< segments of the class scored lower are not the target
  double height_tie = 0.01;       ///< blockers whose tops differ by less count as equally high
  /// \brief With a learned blocking judge: when the most probable pick has no grasp, the
  /// next ones are grasped only if they are right with at least this probability.
  double min_fallback_probability = 0.5;
  /// \brief With a learned blocking judge: another segment of the class counts as a target
  /// when its score x visible fraction is at least this share of the chosen one's. A
  /// detection seen far less than the chosen one is more often a false one, or a sliver.
  double other_target_min_rank_share = 0.25;
  /// \brief With fitted shapes: a pick whose seen points allow no grasp is planned again on
  /// its fitted shape when the fit is good enough by this; a `max_residual` of 0: never.
  FitAcceptance fitted_grasp;
  /// \brief Segments the motion planner found no path to in this frame: their grasps are
  /// not tried again, and the decision goes on down its ranking.
  std::vector<int> unplannable;
  /// \brief The step has tried as many grasps as it may: every segment is passed over like an
  /// unplannable one, so a stuck target is pushed (push_when_stuck).
  bool out_of_grasps = false;
  /// \brief When the target is seen but neither it nor what blocks it can be grasped, drag
  /// the object the decision wanted to take off the wall it lies against
  /// (SweepEstimator::drag), or else push it (SweepEstimator::push), so the next look finds
  /// the pile changed instead of the same dead end.
  bool push_when_stuck = true;
  /// \brief Instead of pushing what is stuck (a drag off a wall still comes first): grasp the
  /// neighbour that stands in the way of most of its fingers', palm's or cup's candidates,
  /// when that one has a grasp. Taking it out makes room for the fingers, where a push
  /// against the pile often moves nothing.
  bool clear_the_way_when_stuck = true;
  /// \brief Sweeps and pushes carried out before on this pile that moved nothing: a line
  /// that would repeat one is taken only when no other is left.
  std::vector<SweepAction> futile_sweeps;
  BlockingParams blocking;
  GraspParams grasp;
  SweepParams sweep;
};

/// \brief Decides the next action and the picking order for one frame.
///
/// Target: of the segments of the class, the one with the highest score x (1 - hidden
/// fraction), i.e. the most confident and most visible. Short-term: grasp the target when
/// nothing blocks it; else grasp the preferred unblocked blocker (rankByPreference) that has
/// a feasible grasp; when the class is not seen, sweep through its most probable hiding
/// place. Long-term: pickingOrder of the target's blocking relation. With a learned blocking
/// judge (`params.blocking.model`), the short-term pick is the first of likelyPicks over
/// the segments of the class seen about as well as the chosen one
/// (`other_target_min_rank_share`) that has a grasp (past the first, only those right with
/// `min_fallback_probability`); the target is then the segment of the class that pick
/// leads to, and the picking order starts with it.
class DecisionMaker {
public:
  /// \brief A decision-maker for this gripper and bin.
  explicit DecisionMaker(const GripperModel& gripper = {}, const BinGeometry& bin = {},
                         const DecisionParams& params = {});

  /// \brief The decision for `target` over `segments` and their `graph`. `occupancy` may be
  /// null (no collision checks). Throws std::invalid_argument when a graph edge names no
  /// segment, or when the target is not seen and its dimensions are not all positive.
  Decision decide(const TargetSpec& target, const Segments& segments, const OcclusionGraph& graph,
                  const OccupancyQuery* occupancy) const;

  /// \brief The parameters in use.
  const DecisionParams& params() const { return params_; }

private:
  // The decision without the push fallback.
  Decision decideGrasp(const TargetSpec& target, const Segments& segments, const OcclusionGraph& graph,
                       const OccupancyQuery* occupancy) const;
  // A stuck segment's fingers meet a neighbour that has a grasp: the action grasps it
  // (clear_the_way_when_stuck). False, and `d` unchanged, when none has.
  bool clearTheWay(Decision& d, int stuck, const Segments& segments, const OccupancyQuery* occupancy) const;
  // Whether the planner found no path to the segment (params().unplannable).
  bool unplannable(int segment) const;
  // The segment's grasp candidates, none feasible when the planner found no path to it.
  std::vector<GraspCandidate> candidatesOf(const Segments& segments, int segment, const OccupancyQuery* occupancy,
                                           const GraspWays* ways) const;
  // With a learned judge: the next object by likelyPicks, the first of them with a grasp,
  // and the target it leads to.
  void takeMostLikely(Decision& d, const Segments& segments, const OcclusionGraph& graph, const BlockingParams& blocking,
                      const OccupancyQuery* occupancy) const;

  GraspEstimator grasps_;
  SweepEstimator sweeps_;
  DecisionParams params_;
};

}  // namespace pilepick
