#pragma once
/// \file
/// \brief With a learned blocking judge, the next object is chosen as the one most probably
/// right to take: free of blockers, and the target or blocking it. Thresholding each pair
/// first and reasoning on the surviving edges loses what the probabilities say: a target
/// blocked at 0.51 and a blocker free at 0.49 look alike.
#include <vector>

#include "pilepick/core/occlusion_graph.h"
#include "pilepick/core/segments.h"
#include "pilepick/decision/blocking.h"

namespace pilepick {

/// \brief One segment as a candidate for the next pick.
struct LikelyPick {
  int segment = -1;
  double free = 1;    ///< P(nothing lies on it): the product of 1 - P(j blocks it) over the other segments
  double useful = 0;  ///< P(it is the target or blocks it): 1 for the target, else the most probable chain of blocking pairs to it
  double score = 0;   ///< free x useful: the probability that taking it is right
  double rank = 0;    ///< free x useful ^ BlockingParams::useful_exponent: what the picks are ordered by
};

/// \brief The target and every segment with a chain of candidate pairs into it, by rank,
/// highest first (ties: the target, then the lower index). Requires `params.model`;
/// throws std::invalid_argument without it or on bad indices.
std::vector<LikelyPick> likelyPicks(int target, const Segments& segments, const OcclusionGraph& graph,
                                    const BlockingParams& params);

}  // namespace pilepick
