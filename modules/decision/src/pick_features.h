#pragma once
// What a pick ranker measures of one candidate pick. The measurements are one table of
// name and function (pick_features.cpp), so a name cannot drift from its value.
#include <vector>

#include "pilepick/core/segments.h"
#include "pilepick/decision/likely_picks.h"
#include "pilepick/decision/shape_fit.h"

namespace pilepick::pick_features {

// What likelyPicks found of one candidate and of the picks around it.
struct PickView {
  const LikelyPick& pick;      // free, useful and rank set
  const Segment& segment;      // the candidate
  const Segment& toward;       // the target its chain ends at
  const ShapeFit* fit;         // the candidate's fitted shape; null when none was fitted
  bool is_target;
  double max_p_into, max_p_out;  // the most probable pair into it / out of it
  int pairs_into;                // pairs into it at P >= 0.1
  int chain_steps;               // pairs from it to `toward`
  double toward_free;            // P(free) of `toward`
  double top_rank;               // the first candidate's rank
  int targets, candidates;
  double highest_top;            // the highest segment top of the frame (m)
  double p_from_toward;          // P(`toward` blocks it); 0 when no such pair
  double log_free_weighted;      // log P(free) with each blocker weighed by its score
};

// The ranker's inputs, in the order of pickFeatureNames().
std::vector<double> featuresOf(const PickView& v);

}  // namespace pilepick::pick_features
