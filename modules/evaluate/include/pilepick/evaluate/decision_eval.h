#pragma once
/// \file
/// \brief The Decision-maker Accuracy Tool's counts and report: does the decision-maker
/// find the target, name a correct object to pick, sweep only when it must, order the
/// whole clearing right, and offer grasps that hold on the true shapes.
#include <string>
#include <utility>
#include <vector>

namespace pilepick {

/// \brief Counts over piles; each rate is a pair of them.
struct DecisionTally {
  int piles = 0;
  int target_visible = 0, found_visible = 0;      ///< target seen at all / the decision found it
  int target_visible10 = 0, found_visible10 = 0;  ///< the same for visible fraction >= 10 %
  int correct_pick = 0;          ///< the next action is right (see evaluateDecisions)
  int sweeps_when_visible = 0;   ///< sweeps although the target was visible (over target_visible)
  int hidden_piles = 0, sweeps_when_hidden = 0;   ///< target not visible at all / swept then
  int ltd_scored = 0, ltd_exact = 0;              ///< piles whose target was found / order exactly right
  int grasps = 0, valid_top3 = 0;                 ///< next actions that grasp / a top-3 candidate holds
  /// Piles whose decision names an object to take but finds no grasp on it: no action.
  /// They are outside `grasps`, so the valid-grasp rate alone does not show them.
  int no_grasp = 0;
  // Planning, for every pile whose action grasps or sweeps.
  int plans_asked = 0, plans_found = 0;           ///< actions that move / a path was found
  int grasp_paths = 0, grasp_paths_touching = 0;  ///< found grasp paths / touching a true object but the grasped one
  int sweep_paths = 0, sweep_paths_touching = 0;  ///< found sweep paths / touching a wall, the floor or the table
  /// Of every plan asked, found or not: machine-dependent, so reported apart from the
  /// tallies (planningTimes), which are the same on every machine.
  std::vector<double> planning_seconds;

  DecisionTally& operator+=(const DecisionTally& o);
};

/// \brief Every count of a DecisionTally with its name (all but planning_seconds).
const std::vector<std::pair<const char*, int DecisionTally::*>>& tallyCounts();

/// \brief a / b, 1 when b is 0.
double rate(int a, int b);

/// \brief The value below which a share `p` (0..1) of `values` lies (nearest rank); 0 when empty.
double percentile(std::vector<double> values, double p);

/// \brief The tallies of several runs as JSON.
std::string decisionJson(const std::vector<std::pair<std::string, DecisionTally>>& runs);

/// \brief One line per run: how many plans, and their median and 95th-percentile time.
std::string planningTimes(const std::vector<std::pair<std::string, DecisionTally>>& runs);

/// \brief The tallies side by side as a markdown table, one column per run.
std::string decisionMarkdown(const std::vector<std::pair<std::string, DecisionTally>>& runs);

}  // namespace pilepick
