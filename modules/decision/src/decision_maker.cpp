#include "pilepick/decision/decision_maker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pilepick/decision/blocking_model.h"
#include "pilepick/decision/fitted_grasps.h"
#include "pilepick/decision/grasp_ways.h"
#include "pilepick/decision/likely_picks.h"
#include "pilepick/decision/picking_order.h"
#include "text.h"

namespace pilepick {
namespace {

// A jaw grasp whose approach is within about 2.5 degrees of straight down is top-down.
const double kLevelTilt = std::acos(0.999);

bool ofClass(const TargetSpec& t, const Segment& s) {
  return t.class_id > 0 ? s.class_id == t.class_id : !t.class_name.empty() && s.class_name == t.class_name;
}

std::string list(const std::vector<int>& v) {
  std::string s;
  for (int i : v) s += (s.empty() ? "" : ", ") + std::to_string(i);
  return s.empty() ? "none" : s;
}

}  // namespace

DecisionMaker::DecisionMaker(const GripperModel& gripper, const BinGeometry& bin, const DecisionParams& params)
    : grasps_(gripper, bin, params.grasp), sweeps_(gripper, bin, params.sweep), params_(params) {}

Decision DecisionMaker::decide(const TargetSpec& target, const Segments& segments, const OcclusionGraph& graph,
                               const OccupancyQuery* occupancy) const {
  Decision d = decideGrasp(target, segments, graph, occupancy);
  if (d.action.kind != ActionKind::None || !params_.push_when_stuck || d.instances.empty()) return d;
  const int stuck = d.next_object >= 0 ? d.next_object : d.target;
  if (stuck < 0) return d;
  // Against a wall no finger fits beside it and a push only slides it along the wall: it is
  // dragged off the wall by its top instead.
  SweepEstimate move = sweeps_.drag(stuck, segments, params_.futile_sweeps);
  d.evidence.insert(d.evidence.end(), move.evidence.begin(), move.evidence.end());
  if (!move.found && params_.clear_the_way_when_stuck && clearTheWay(d, stuck, segments, occupancy)) return d;
  if (!move.found) {
    move = sweeps_.push(stuck, segments, occupancy, params_.futile_sweeps);
    d.evidence.insert(d.evidence.end(), move.evidence.begin(), move.evidence.end());
  }
  if (!move.found) return d;
  d.action.kind = ActionKind::Sweep;
  d.action.sweep = move.sweep;
  d.action.reason = "stuck (" + d.action.reason + "): " +
                    (move.sweep.drag ? "drag " + text::segment(segments, stuck) + " off the wall"
                                     : "push " + text::segment(segments, stuck) + " to change the pile");
  return d;
}

bool DecisionMaker::clearTheWay(Decision& d, int stuck, const Segments& segments, const OccupancyQuery* occupancy) const {
  if (!occupancy) return false;
  const GraspWays* ways = params_.blocking.grasp_ways;
  // What stands in the way of the stuck object's fingers, most often in the way first.
  std::vector<std::pair<int, int>> in_way;  // (segment, candidates it blocks)
  for (const GraspCandidate& c : candidatesOf(segments, stuck, occupancy, ways))
    for (const int j : c.colliders) {
      if (j == stuck || j < 0 || j >= static_cast<int>(segments.size())) continue;
      auto at = std::find_if(in_way.begin(), in_way.end(), [&](const auto& e) { return e.first == j; });
      if (at == in_way.end()) in_way.push_back({j, 1});
      else ++at->second;
    }
  std::stable_sort(in_way.begin(), in_way.end(), [&](const auto& a, const auto& b) {
    if (a.second != b.second) return a.second > b.second;
    return topHeight(segments[static_cast<std::size_t>(a.first)]) > topHeight(segments[static_cast<std::size_t>(b.first)]);
  });
  for (const auto& [j, count] : in_way) {
    auto candidates = candidatesOf(segments, j, occupancy, ways);
    const GraspCandidate* best = bestGrasp(candidates);
    if (!best) continue;
    d.next_object = j;
    d.action.kind = ActionKind::Grasp;
    d.action.grasp = {j, best->pose, best->opening, {}, best->tool};
    d.action.reason = "stuck (" + d.action.reason + "): " + text::segment(segments, j) + " stands in the way of " +
                      std::to_string(count) + " of " + text::segment(segments, stuck) +
                      "'s grasps: take it out of the way; grasp score " + text::num("%.2f", best->score) +
                      (best->tool == Tool::Suction ? " by suction" : "");
    d.action.grasp.candidates = std::move(candidates);
    return true;
  }
  return false;
}

bool DecisionMaker::unplannable(int segment) const {
  return params_.out_of_grasps ||
         std::find(params_.unplannable.begin(), params_.unplannable.end(), segment) != params_.unplannable.end();
}

std::vector<GraspCandidate> DecisionMaker::candidatesOf(const Segments& segments, int segment,
                                                        const OccupancyQuery* occupancy, const GraspWays* ways) const {
  std::vector<GraspCandidate> candidates =
      ways ? ways->candidates[static_cast<std::size_t>(segment)] : grasps_.estimate(segments[static_cast<std::size_t>(segment)], segment, occupancy);
  if (!unplannable(segment)) return candidates;
  const bool planned = std::find(params_.unplannable.begin(), params_.unplannable.end(), segment) != params_.unplannable.end();
  for (GraspCandidate& c : candidates)
    if (c.feasible) {
      c.feasible = false;
      c.score = 0;
      c.rejection = planned ? "no path: the planner found none to it in this frame"
                            : "not tried: the step has tried as many grasps as it may";
    }
  return candidates;
}

Decision DecisionMaker::decideGrasp(const TargetSpec& target, const Segments& segments, const OcclusionGraph& graph,
                                    const OccupancyQuery* occupancy) const {
  const int n = static_cast<int>(segments.size());
  for (const auto& e : graph.edges)
    if (e.occluder < 0 || e.occluder >= n || e.occludee < 0 || e.occludee >= n)
      throw std::invalid_argument("occlusion graph edge " + std::to_string(e.occluder) + " -> " +
                                  std::to_string(e.occludee) + " names no segment (" + std::to_string(n) + " segments)");
  Decision d;
  d.target_class_id = target.class_id;
  d.target_class_name = target.class_name;
  const std::string wanted = target.class_name.empty() ? "class " + std::to_string(target.class_id)
                                                       : "'" + target.class_name + "'";

  // The target: the most confident and most visible segment of the class.
  for (int i = 0; i < n; ++i)
    if (ofClass(target, segments[i]) && segments[i].score >= params_.min_target_score) {
      const Segment& s = segments[i];
      d.instances.push_back({i, s.score, s.hidden_fraction, s.score * (1 - s.hidden_fraction)});
    }
  std::stable_sort(d.instances.begin(), d.instances.end(),
                   [](const TargetInstance& a, const TargetInstance& b) { return a.rank > b.rank; });

  if (d.instances.empty()) {
    d.evidence.push_back("no segment of " + wanted + " among " + std::to_string(n) +
                         " segments: look where it may hide");
    const SweepEstimate sweep = sweeps_.estimate(target.dimensions, segments, occupancy, params_.futile_sweeps);
    d.hiding_places = sweep.places;
    d.evidence.insert(d.evidence.end(), sweep.evidence.begin(), sweep.evidence.end());
    if (sweep.found) {
      d.action.kind = ActionKind::Sweep;
      d.action.sweep = sweep.sweep;
      const HidingPlace& h = sweep.places.front();
      d.action.reason = "target not seen: sweep through its most probable hiding place, under " +
                        text::segment(segments, h.segment) + " (p=" + text::num("%.2f", h.probability) + ")";
    } else {
      d.action.reason = "target not seen and " + (sweep.evidence.empty() ? std::string("no sweep") : sweep.evidence.back());
    }
    return d;
  }

  const TargetInstance& chosen = d.instances.front();
  d.target = chosen.segment;
  std::string why = "target: " + text::segment(segments, d.target) + ", score " + text::num("%.2f", chosen.score) + ", hidden " +
                    text::num("%.0f", 100 * chosen.hidden_fraction) + " %";
  if (d.instances.size() > 1)
    why += "; best of " + std::to_string(d.instances.size()) + " by score x visible fraction (" +
           text::num("%.2f", chosen.rank) + " vs next " + text::num("%.2f", d.instances[1].rank) + " for segment " +
           std::to_string(d.instances[1].segment) + ")";
  d.evidence.push_back(why);

  // The learned judge also weighs what stands in the way of each segment's grasps; a caller
  // deciding the same frame again passes the ways it already has.
  BlockingParams blocking = params_.blocking;
  GraspWays ways;
  if (blocking.model && occupancy && !blocking.grasp_ways) {
    ways = graspWays(segments, grasps_, *occupancy);
    blocking.grasp_ways = &ways;
  }
  // With the judge, the pick chooses among the class's segments first: the target is the one
  // its chain leads to.
  if (blocking.model) takeMostLikely(d, segments, graph, blocking, occupancy);
  const BlockingRelation relation(d.target, segments, graph, blocking);
  d.blockers = relation.blockers();
  d.blocking = relation.edges();
  for (const auto& e : d.blocking) d.evidence.push_back(e.evidence);
  d.evidence.insert(d.evidence.end(), relation.cycleNotes().begin(), relation.cycleNotes().end());
  d.order = pickingOrder(relation, segments, params_.height_tie);
  if (blocking.model) {
    // The picking order starts with what is taken next.
    if (d.next_object == d.target) {
      d.order.assign(1, d.target);
      d.evidence.push_back("picking order: " + list(d.order) + " (the target alone)");
      return d;
    }
    auto at = std::find(d.order.begin(), d.order.end(), d.next_object);
    if (at != d.order.end()) d.order.erase(at);
    d.order.insert(d.order.begin(), d.next_object);
    d.evidence.push_back("picking order: " + list(d.order) + " (the next pick first, the target last)");
    return d;
  }
  d.evidence.push_back("picking order: " + list(d.order) + " (the target last)");

  if (d.blockers.empty()) {
    d.next_object = d.target;
    auto candidates = candidatesOf(segments, d.target, occupancy, nullptr);
    if (const GraspCandidate* best = bestGrasp(candidates)) {
      d.action.kind = ActionKind::Grasp;
      d.action.grasp = {d.target, best->pose, best->opening, {}, best->tool};
      d.action.reason = "nothing blocks the target: grasp it (score " + text::num("%.2f", best->score) +
                        (best->tool == Tool::Suction ? std::string(", by suction)")
                                                     : ", opening " + text::num("%.3f", best->opening) + " m)");
      d.action.grasp.candidates = std::move(candidates);
    } else {
      d.action.reason = "nothing blocks the target but there is no grasp for it: " + rejectionSummary(candidates);
    }
    return d;
  }

  // Blocked: take the preferred blocker nothing blocks that the gripper can hold.
  std::vector<int> free;
  for (int b : d.blockers)
    if (relation.unblocked(b)) free.push_back(b);
  const std::vector<int> ranked = rankByPreference(free, relation, segments, params_.height_tie);
  d.evidence.push_back("unblocked blockers, preferred first: " + list(ranked));
  if (!ranked.empty()) d.next_object = ranked.front();
  std::string failures;
  for (std::size_t k = 0; k < ranked.size(); ++k) {
    const int b = ranked[k];
    auto candidates = candidatesOf(segments, b, occupancy, nullptr);
    const GraspCandidate* best = bestGrasp(candidates);
    if (!best) {
      const std::string line = text::segment(segments, b) + " has no grasp: " + rejectionSummary(candidates);
      d.evidence.push_back(line);
      failures += (failures.empty() ? "" : "; ") + line;
      continue;
    }
    const int steps = relation.stepsToTarget(b);
    d.next_object = b;
    d.action.kind = ActionKind::Grasp;
    d.action.grasp = {b, best->pose, best->opening, {}, best->tool};
    d.action.reason = text::segment(segments, b) + " blocks the target " +
                      (steps == 1 ? std::string("directly") : "through " + std::to_string(steps - 1) + " other(s)") +
                      " and nothing blocks it; " +
                      (k == 0 ? "preferred of " + std::to_string(ranked.size()) + " unblocked blocker(s): top " +
                                    text::num("%.3f", topHeight(segments[b])) + " m, hides " +
                                    std::to_string(relation.occludedTargetPx(b)) + " target px"
                              : "the preferred ones have no grasp") +
                      "; grasp score " + text::num("%.2f", best->score) +
                      (best->tool == Tool::Suction ? " by suction" : "");
    d.action.grasp.candidates = std::move(candidates);
    return d;
  }
  d.action.reason = "the target is blocked and no unblocked blocker can be grasped: " +
                    (failures.empty() ? std::string("none is unblocked") : failures);
  return d;
}

void DecisionMaker::takeMostLikely(Decision& d, const Segments& segments, const OcclusionGraph& graph,
                                   const BlockingParams& blocking, const OccupancyQuery* occupancy) const {
  std::vector<int> targets;
  for (const TargetInstance& t : d.instances)
    if (targets.empty() || t.rank >= params_.other_target_min_rank_share * d.instances.front().rank) targets.push_back(t.segment);
  const std::vector<LikelyPick> picks = likelyPicks(targets, segments, graph, blocking);
  const bool ranked = blocking.model->pickRanker() != nullptr;
  std::string line = ranked ? std::string("most likely to take next (P free x P target or blocking it, then P right by the judge's pick ranker):")
                            : "most likely to take next (P free x P target or blocking it, ranked with the latter ^ " +
                                  text::num("%.2f", blocking.useful_exponent) + "):";
  for (std::size_t k = 0; k < picks.size() && k < 4; ++k)
    line += " " + text::segment(segments, picks[k].segment) + " " + text::num("%.2f", picks[k].free) + " x " +
            text::num("%.2f", picks[k].useful) + (ranked ? " -> " + text::num("%.2f", picks[k].score) : std::string()) +
            (k + 1 < std::min<std::size_t>(picks.size(), 4) ? ";" : "");
  d.evidence.push_back(line);
  for (const LikelyPick& c : picks) d.likely_picks.push_back({c.segment, c.free, c.useful, c.score, c.features});
  const int chooser = d.target;
  d.next_object = picks.front().segment;
  d.target = picks.front().toward;
  std::string failures;
  int unlikely = 0;
  // Targets the first pick found without a hold: nothing taken instead clears the way to them.
  std::vector<int> holdless;
  for (std::size_t k = 0; k < picks.size(); ++k) {
    const LikelyPick& c = picks[k];
    const bool is_target = c.segment == c.toward;
    if (k > 0 && !is_target && std::find(holdless.begin(), holdless.end(), c.toward) != holdless.end()) continue;
    // Past the first pick, only one more likely right than wrong is worth the trip.
    if (k > 0 && c.score < params_.min_fallback_probability) {
      ++unlikely;
      continue;
    }
    // The grasp ways already hold every segment's candidates.
    auto candidates = candidatesOf(segments, c.segment, occupancy, blocking.grasp_ways);
    if (blocking.shape_fits) preferGraspsThatHoldOnFittedShapes(candidates, c.segment, *blocking.shape_fits, grasps_.gripper());
    const GraspCandidate* best = bestGrasp(candidates);
    bool on_shape = false;
    // A leaned grasp that misses the fitted shape gives way to a grasp planned on that shape:
    // the jaws lean only where the seen points leave no top-down grasp.
    const bool leaned_misses = best && best->tool == Tool::Jaws && leanFromDown(*best) > kLevelTilt &&
                               !best->on_fitted_shapes.empty() && best->on_fitted_shapes != "holds";
    if ((!best || leaned_misses) && !unplannable(c.segment) && blocking.shape_fits && params_.fitted_grasp.max_residual > 0) {
      std::vector<GraspCandidate> shaped = graspsOnFittedShape(grasps_, segments, c.segment, *blocking.shape_fits,
                                                               params_.fitted_grasp, occupancy);
      if (bestGrasp(shaped)) {
        d.evidence.push_back(text::segment(segments, c.segment) +
                             (leaned_misses ? " has its best grasp leaned, and it misses its fitted shape (" + best->on_fitted_shapes
                                            : " has no grasp on its seen points (" + rejectionSummary(candidates)) +
                             "); planned on its fitted shape");
        candidates = std::move(shaped);
        best = bestGrasp(candidates);
        on_shape = true;
      } else {
        d.evidence.push_back(text::segment(segments, c.segment) + " is not grasped on its fitted shape: " +
                             (shaped.empty() ? fitRefusal(blocking.shape_fits->fits[c.segment], params_.fitted_grasp)
                                             : "no grasp there either (" + rejectionSummary(shaped) + ")"));
      }
    }
    if (!best) {
      const std::string why = text::segment(segments, c.segment) + " has no grasp: " + rejectionSummary(candidates);
      d.evidence.push_back(why);
      failures += (failures.empty() ? "" : "; ") + why;
      if (is_target && k == 0) holdless.push_back(c.segment);
      continue;
    }
    d.next_object = c.segment;
    d.target = c.toward;
    d.action.kind = ActionKind::Grasp;
    d.action.grasp = {c.segment, best->pose, best->opening, {}, best->tool};
    d.action.reason = (is_target ? "the target" : text::segment(segments, c.segment)) + " is free with probability " +
                      text::num("%.2f", c.free) +
                      (is_target ? std::string() : " and blocks the target with " + text::num("%.2f", c.useful)) +
                      (k == 0 ? ": the most likely pick" : ": the more likely picks have no grasp") + "; grasp score " +
                      text::num("%.2f", best->score) + (best->tool == Tool::Suction ? " by suction" : "") +
                      (on_shape ? ", planned on its fitted shape" : "");
    d.action.grasp.candidates = std::move(candidates);
    break;
  }
  if (unlikely > 0 && d.action.kind != ActionKind::Grasp)
    d.evidence.push_back(std::to_string(unlikely) + " more picks are right with a probability below " +
                         text::num("%.2f", params_.min_fallback_probability) + ": not tried");
  if (d.action.kind != ActionKind::Grasp) d.action.reason = "no grasp for the likely picks: " + failures;
  if (d.target != chooser)
    d.evidence.push_back("target: " + text::segment(segments, d.target) + " of the " + std::to_string(targets.size()) +
                         " segments of the class, the one the most likely pick leads to");
}

}  // namespace pilepick
