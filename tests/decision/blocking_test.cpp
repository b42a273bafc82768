// The blocking relation: occlusion edges, lift-corridor intrusions, transitivity, cycles.
#include <gtest/gtest.h>

#include <algorithm>

#include "pile_builder.h"
#include "pilepick/decision/blocking.h"
#include "pilepick/decision/picking_order.h"

using namespace pilepick;
using namespace pilepick::testing;

namespace {

const BlockingEdge* find(const BlockingRelation& r, int blocker, int blocked, BlockReason reason) {
  for (const auto& e : r.edges())
    if (e.blocker == blocker && e.blocked == blocked && e.reason == reason) return &e;
  return nullptr;
}

// For the tests of the graph logic alone: occlusion edges count wherever the segments lie.
BlockingParams graphOnly() {
  BlockingParams p;
  p.min_over_points = 0;
  return p;
}

}  // namespace

TEST(Blocking, NothingAboveMeansNoBlockers) {
  Segments segs{boxSegment(1, "a", {0, 0}, 0.10, 0.04, 0, 0.03), boxSegment(2, "b", {0.1, 0}, 0.05, 0.05, 0, 0.06)};
  const BlockingRelation r(0, segs, OcclusionGraph{2, {}});
  EXPECT_TRUE(r.blockers().empty());
  EXPECT_TRUE(r.unblocked(0));
}

TEST(Blocking, TallNeighbourBesideTheTargetIsNoBlocker) {
  // Higher than the target, but outside its footprint: lifting straight up clears it.
  Segments segs{boxSegment(1, "a", {0, 0}, 0.10, 0.04, 0, 0.03), boxSegment(2, "b", {0, 0.045}, 0.05, 0.04, 0, 0.12)};
  const BlockingRelation r(0, segs, OcclusionGraph{2, {}});
  EXPECT_TRUE(r.blockers().empty());
}

TEST(Blocking, OcclusionByANeighbourBesideTheTargetIsNoBlocker) {
  // Seen at a slant, a taller neighbour hides the target's side: the graph has the edge,
  // but none of the neighbour's surface lies over the target.
  Segments segs{boxSegment(1, "target", {0, 0}, 0.10, 0.04, 0, 0.03), boxSegment(2, "beside", {0, 0.045}, 0.05, 0.04, 0, 0.12)};
  EXPECT_TRUE(BlockingRelation(0, segs, OcclusionGraph{2, {edge(1, 0)}}).blockers().empty());
  // Reaching a few millimetres over the target's footprint, it counts again.
  segs[1] = boxSegment(2, "overhanging", {0, 0.035}, 0.05, 0.04, 0, 0.12);
  const BlockingRelation r(0, segs, OcclusionGraph{2, {edge(1, 0)}});
  EXPECT_EQ(r.blockers(), std::vector<int>{1});
  EXPECT_NE(find(r, 1, 0, BlockReason::Occlusion), nullptr);
}

TEST(Blocking, CorridorByPointsAndByHiddenFullBox) {
  Segments segs{boxSegment(1, "target", {0, 0}, 0.10, 0.04, 0, 0.03),
                boxSegment(2, "on top", {0.03, 0}, 0.06, 0.05, 0.03, 0.06),
                boxSegment(3, "lying across, seen off the target", {-0.06, 0}, 0.08, 0.04, 0.03, 0.05)};
  // Segment 2's points over the target; of segment 3 only the part beyond the target is seen.
  segs[2].points.erase(std::remove_if(segs[2].points.begin(), segs[2].points.end(),
                                      [](const Eigen::Vector3f& p) { return p.x() > -0.05; }),
                       segs[2].points.end());
  segs[2].hidden_fraction = 0.6;
  const BlockingRelation r(0, segs, OcclusionGraph{3, {}});
  EXPECT_EQ(r.blockers(), (std::vector<int>{1, 2}));
  const BlockingEdge* by_points = find(r, 1, 0, BlockReason::Corridor);
  ASSERT_NE(by_points, nullptr);
  EXPECT_GE(by_points->corridor_points, 10);
  EXPECT_NEAR(by_points->height_above, 0.03, 1e-6);
  const BlockingEdge* by_box = find(r, 2, 0, BlockReason::Corridor);
  ASSERT_NE(by_box, nullptr);
  EXPECT_EQ(by_box->corridor_points, 0);
  EXPECT_GE(by_box->corridor_overlap, 0.2);
  EXPECT_NE(by_box->evidence.find("lift corridor"), std::string::npos);
}

TEST(Blocking, BoxUnderTheTargetIsNoBlockerWhenTheGraphSaysSo) {
  // Segment 1 leans under the target: its full box rises above the target's top far away.
  Segments segs{boxSegment(1, "target", {0, 0}, 0.10, 0.04, 0.02, 0.05),
                boxSegment(2, "under", {0.05, 0}, 0.14, 0.06, 0, 0.08)};
  segs[1].points.clear();  // its seen part is beyond the target's footprint, below its top
  for (double x = 0.08; x < 0.12; x += 0.004)
    for (double y = -0.03; y <= 0.03; y += 0.004) segs[1].points.emplace_back(float(x), float(y), 0.045f);
  EXPECT_FALSE(BlockingRelation(0, segs, OcclusionGraph{2, {edge(0, 1)}}).blockers().size());
  // Without the edge the box evidence stands: one object too many is safer than none.
  EXPECT_EQ(BlockingRelation(0, segs, OcclusionGraph{2, {}}).blockers(), std::vector<int>{1});
}

TEST(Blocking, TransitiveBlockersAndSteps) {
  Segments segs(4);
  for (auto& s : segs) s = boxSegment(1, "x", {0, 0}, 0.05, 0.05, 0, 0.01);
  segs[0] = boxSegment(1, "t", {-0.15, 0}, 0.05, 0.05, 0, 0.02);
  segs[1] = boxSegment(1, "b", {-0.05, 0}, 0.05, 0.05, 0, 0.04);
  segs[2] = boxSegment(1, "c", {0.05, 0}, 0.05, 0.05, 0, 0.06);
  segs[3] = boxSegment(1, "unrelated", {0.15, 0}, 0.05, 0.05, 0, 0.08);
  // Footprints apart, so only the graph relates them: 2 covers 1 covers 0.
  const BlockingRelation r(0, segs, OcclusionGraph{4, {edge(2, 1), edge(1, 0), edge(3, 3)}}, graphOnly());
  EXPECT_EQ(r.blockers(), (std::vector<int>{1, 2}));
  EXPECT_EQ(r.stepsToTarget(1), 1);
  EXPECT_EQ(r.stepsToTarget(2), 2);
  EXPECT_EQ(r.stepsToTarget(3), -1);
  EXPECT_EQ(r.blockersOf(1), std::vector<int>{2});
  EXPECT_TRUE(r.unblocked(2));
  EXPECT_FALSE(r.unblocked(1));
  EXPECT_EQ(pickingOrder(r, segs), (std::vector<int>{2, 1, 0}));
}

TEST(Blocking, CycleThroughTheTargetIsBrokenAtItsWeakestEdge) {
  Segments segs{boxSegment(1, "t", {-0.1, 0}, 0.05, 0.05, 0, 0.03), boxSegment(2, "a", {0.1, 0}, 0.05, 0.05, 0, 0.05)};
  // 1 covers the target clearly; the target "covers" 1 only ambiguously.
  const BlockingRelation r(0, segs, OcclusionGraph{2, {edge(1, 0, 500), edge(0, 1, 20, true)}}, graphOnly());
  EXPECT_EQ(r.blockers(), std::vector<int>{1});
  ASSERT_EQ(r.cycleNotes().size(), 1u);
  EXPECT_EQ(r.cycleNotes()[0].substr(0, 29), "cycle 0 -> 1 -> 0: dropped 0 ");
  EXPECT_EQ(pickingOrder(r, segs), (std::vector<int>{1, 0}));
}

TEST(Blocking, PreferenceIsHighestThenMostTargetHidden) {
  Segments segs{boxSegment(1, "t", {0, 0}, 0.05, 0.05, 0, 0.02), boxSegment(2, "low", {-0.1, 0}, 0.05, 0.05, 0, 0.05),
                boxSegment(3, "high", {0.1, 0}, 0.05, 0.05, 0, 0.09), boxSegment(4, "high, hides more", {0.1, 0.1}, 0.05, 0.05, 0, 0.085)};
  const BlockingRelation r(0, segs, OcclusionGraph{4, {edge(1, 0, 900), edge(2, 0, 100), edge(3, 0, 300)}}, graphOnly());
  // 2 and 3 are equally high (within 1 cm); 3 hides more of the target; 1 is lowest.
  EXPECT_EQ(rankByPreference({1, 2, 3}, r, segs), (std::vector<int>{3, 2, 1}));
  EXPECT_EQ(rankByPreference({1, 2, 3}, r, segs, 0.001), (std::vector<int>{2, 3, 1}));
}

TEST(Blocking, BadIndicesThrow) {
  Segments segs{boxSegment(1, "t", {0, 0}, 0.05, 0.05, 0, 0.02)};
  EXPECT_THROW(BlockingRelation(1, segs, OcclusionGraph{1, {}}), std::invalid_argument);
  EXPECT_THROW(BlockingRelation(0, segs, OcclusionGraph{1, {edge(0, 5)}}), std::invalid_argument);
}
