#pragma once
/// \file
/// \brief The long-term decision: the order of picks that clears a target, each pick
/// unblocked when its turn comes, the target last.
#include <vector>

#include "pilepick/core/segments.h"
#include "pilepick/decision/blocking.h"

namespace pilepick {

/// \brief `candidates` best first: the fewest steps from the target first (a direct blocker
/// is in the way for certain, one blocking through others only if every link holds); then
/// the highest top, because what lies highest is least likely to rest on something unseen;
/// tops within `height_tie` of the highest count as equally high and among those the one
/// hiding most of the target wins (its removal reveals most); then the lower index, so the
/// order is deterministic.
std::vector<int> rankByPreference(const std::vector<int>& candidates, const BlockingRelation& relation,
                                  const Segments& segments, double height_tie = 0.01);

/// \brief A topological order of the relation's (acyclic) active edges over the target and
/// its blockers: at each step the preferred segment (rankByPreference) among those nothing
/// left blocks. Ends with the target; just the target when nothing blocks it.
std::vector<int> pickingOrder(const BlockingRelation& relation, const Segments& segments,
                              double height_tie = 0.01);

}  // namespace pilepick
