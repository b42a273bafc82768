#pragma once
// What the learned blocking judge measures of one candidate pair. The measurements are one
// table of name and function (pair_features.cpp), so a name cannot drift from its value.
#include <vector>

#include "pair_check.h"

namespace pilepick::pair_check {

// The judge's inputs, in the order of blockingFeatureNames(), for blocker j and blocked i;
// `alone` is what measureAlone() found of each segment.
std::vector<double> featuresOf(const PairCheck& c, int j, int i, const Segments& segments, const std::vector<Alone>& alone,
                               const BlockingParams& params);

}  // namespace pilepick::pair_check
