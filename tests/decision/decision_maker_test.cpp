// The decision-maker end to end on hand-built piles: what it grasps, in which order, and
// when it sweeps instead.
#include <gtest/gtest.h>

#include <algorithm>

#include "pile_builder.h"
#include "pilepick/decision/decision_maker.h"

using namespace pilepick;
using namespace pilepick::testing;

namespace {

constexpr int kSponge = 12, kMint = 8, kTuna = 4, kCereal = 9, kSoda = 2;

TargetSpec sponge() { return {kSponge, "sponge", Eigen::Vector3d(0.11, 0.07, 0.04)}; }

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

// A sponge with a mint box and a tuna can side by side on it.
Segments twoOnTheSponge() {
  Segments segs{boxSegment(kSponge, "sponge", {0.0, 0.0}, 0.10, 0.04, 0, 0.03),
                boxSegment(kMint, "mint_box", {-0.02, 0.0}, 0.05, 0.05, 0.03, 0.055),
                boxSegment(kTuna, "tuna_can", {0.02, 0.0}, 0.05, 0.05, 0.03, 0.058)};
  hideUnder(segs[0], segs[1]);
  hideUnder(segs[0], segs[2]);
  return segs;
}

}  // namespace

TEST(DecisionMaker, TargetOnTopIsGrasped) {
  Segments segs{boxSegment(kMint, "mint_box", {0.12, 0.0}, 0.095, 0.06, 0, 0.02),
                boxSegment(kSponge, "sponge", {-0.02, 0.0}, 0.10, 0.04, 0, 0.03)};
  OcclusionGraph graph{2, {}};
  BoxOccupancy occ;
  occ.addSegments(segs);
  const Decision d = DecisionMaker().decide(sponge(), segs, graph, &occ);
  EXPECT_EQ(d.target, 1);
  ASSERT_EQ(d.action.kind, ActionKind::Grasp) << d.action.reason;
  EXPECT_EQ(d.action.grasp.segment, 1);
  EXPECT_TRUE(d.blockers.empty());
  EXPECT_EQ(d.order, std::vector<int>{1});
  // Across the 40 mm side, with the margin and, free all round, the widest extra.
  EXPECT_NEAR(d.action.grasp.opening, 0.04 + GraspParams{}.opening_margin + GraspParams{}.extra_openings.front(), 1e-6);
  EXPECT_NEAR(std::abs(d.action.grasp.pose.linear().col(0).y()), 1.0, 1e-6);
  EXPECT_NEAR(d.action.grasp.pose.linear().col(2).z(), -1.0, 1e-9);
  EXPECT_GT(d.action.grasp.pose.translation().z(), 0.0);
  EXPECT_LT(d.action.grasp.pose.translation().z(), 0.03);
  EXPECT_TRUE(has(d.action.reason, "nothing blocks the target"));
}

TEST(DecisionMaker, BestInstanceOfSeveralIsTheTarget) {
  Segments segs{boxSegment(kSponge, "sponge", {-0.1, 0.0}, 0.10, 0.04, 0, 0.03),
                boxSegment(kSponge, "sponge", {0.1, 0.0}, 0.10, 0.04, 0, 0.03)};
  segs[0].score = 0.9;
  segs[0].hidden_fraction = 0.5;  // rank 0.45
  segs[1].score = 0.8;            // rank 0.80
  const Decision d = DecisionMaker().decide(sponge(), segs, OcclusionGraph{2, {}}, nullptr);
  EXPECT_EQ(d.target, 1);
  ASSERT_EQ(d.instances.size(), 2u);
  EXPECT_EQ(d.instances[1].segment, 0);
  EXPECT_TRUE(has(joined(d.evidence), "best of 2")) << joined(d.evidence);
}

TEST(DecisionMaker, TargetUnderOneObjectGraspsThatObject) {
  Segments segs{boxSegment(kSponge, "sponge", {0.0, 0.0}, 0.10, 0.04, 0, 0.03),
                boxSegment(kMint, "mint_box", {0.01, 0.0}, 0.06, 0.05, 0.03, 0.055)};
  hideUnder(segs[0], segs[1]);
  OcclusionGraph graph{2, {edge(1, 0, 600)}};
  BoxOccupancy occ;
  occ.addSegments(segs);
  const Decision d = DecisionMaker().decide(sponge(), segs, graph, &occ);
  EXPECT_EQ(d.target, 0);
  ASSERT_EQ(d.action.kind, ActionKind::Grasp) << d.action.reason;
  EXPECT_EQ(d.action.grasp.segment, 1);
  EXPECT_EQ(d.blockers, std::vector<int>{1});
  EXPECT_EQ(d.order, (std::vector<int>{1, 0}));
  EXPECT_TRUE(std::any_of(d.blocking.begin(), d.blocking.end(), [](const BlockingEdge& e) {
    return e.blocker == 1 && e.blocked == 0 && e.reason == BlockReason::Occlusion && e.overlap_px == 600;
  }));
  EXPECT_TRUE(has(d.action.reason, "directly")) << d.action.reason;
}

TEST(DecisionMaker, ChainOfThreeIsPickedTopDown) {
  // tuna (2) on mint (1) on the sponge (0); the tuna does not reach over the sponge.
  Segments segs{boxSegment(kSponge, "sponge", {0.0, 0.0}, 0.10, 0.04, 0, 0.03),
                boxSegment(kMint, "mint_box", {0.05, 0.0}, 0.08, 0.05, 0.03, 0.06),
                boxSegment(kTuna, "tuna_can", {0.10, 0.0}, 0.04, 0.04, 0.06, 0.09)};
  hideUnder(segs[1], segs[2]);
  hideUnder(segs[0], segs[1]);
  OcclusionGraph graph{3, {edge(2, 1), edge(1, 0)}};
  BoxOccupancy occ;
  occ.addSegments(segs);
  const Decision d = DecisionMaker().decide(sponge(), segs, graph, &occ);
  EXPECT_EQ(d.order, (std::vector<int>{2, 1, 0}));
  EXPECT_EQ(d.blockers, (std::vector<int>{1, 2}));
  ASSERT_EQ(d.action.kind, ActionKind::Grasp) << d.action.reason;
  EXPECT_EQ(d.action.grasp.segment, 2);
  EXPECT_TRUE(has(d.action.reason, "through 1 other")) << d.action.reason;
}

TEST(DecisionMaker, TwoObjectsOnTheTargetEitherFirstBothInTheOrder) {
  const Segments segs = twoOnTheSponge();
  const OcclusionGraph graph{3, {edge(1, 0, 300), edge(2, 0, 350)}};
  BoxOccupancy occ;
  occ.addSegments(segs);
  const Decision d = DecisionMaker().decide(sponge(), segs, graph, &occ);
  ASSERT_EQ(d.action.kind, ActionKind::Grasp) << d.action.reason;
  EXPECT_TRUE(d.action.grasp.segment == 1 || d.action.grasp.segment == 2);
  ASSERT_EQ(d.order.size(), 3u);
  EXPECT_EQ(d.order.back(), 0);
  EXPECT_EQ(std::count(d.order.begin(), d.order.end(), 1), 1);
  EXPECT_EQ(std::count(d.order.begin(), d.order.end(), 2), 1);
  // The next action is the first of the order.
  EXPECT_EQ(d.order.front(), d.action.grasp.segment);
}

TEST(DecisionMaker, CorridorIntrusionWithoutAnEdgeBlocks) {
  Segments segs{boxSegment(kSponge, "sponge", {0.0, 0.0}, 0.10, 0.04, 0, 0.03),
                boxSegment(kMint, "mint_box", {0.03, 0.0}, 0.06, 0.05, 0.03, 0.055)};
  hideUnder(segs[0], segs[1]);
  BoxOccupancy occ;
  occ.addSegments(segs);
  const Decision d = DecisionMaker().decide(sponge(), segs, OcclusionGraph{2, {}}, &occ);
  EXPECT_EQ(d.blockers, std::vector<int>{1});
  ASSERT_EQ(d.blocking.size(), 1u);
  EXPECT_EQ(d.blocking[0].reason, BlockReason::Corridor);
  EXPECT_GT(d.blocking[0].corridor_points, 0);
  ASSERT_EQ(d.action.kind, ActionKind::Grasp) << d.action.reason;
  EXPECT_EQ(d.action.grasp.segment, 1);
}

TEST(DecisionMaker, CycleIsBrokenAndMarked) {
  Segments segs{boxSegment(kSponge, "sponge", {0.0, 0.0}, 0.10, 0.04, 0, 0.03),
                boxSegment(kMint, "mint_box", {-0.02, 0.0}, 0.05, 0.05, 0.03, 0.055),
                boxSegment(kTuna, "tuna_can", {0.02, 0.0}, 0.05, 0.05, 0.03, 0.058)};
  // 1 and 2 each claim to cover the other; 1 -> 2 is the ambiguous one.
  OcclusionGraph graph{3, {edge(1, 0), edge(2, 0), edge(1, 2, 50, true), edge(2, 1, 60)}};
  const Decision d = DecisionMaker().decide(sponge(), segs, graph, nullptr);
  const auto dropped = std::count_if(d.blocking.begin(), d.blocking.end(), [](const BlockingEdge& e) { return e.cycle_broken; });
  EXPECT_EQ(dropped, 1);
  const auto it = std::find_if(d.blocking.begin(), d.blocking.end(), [](const BlockingEdge& e) { return e.cycle_broken; });
  ASSERT_NE(it, d.blocking.end());
  EXPECT_EQ(it->blocker, 1);
  EXPECT_EQ(it->blocked, 2);
  EXPECT_TRUE(has(joined(d.evidence), "cycle 1 -> 2 -> 1: dropped 1 -> 2")) << joined(d.evidence);
  EXPECT_EQ(d.order, (std::vector<int>{2, 1, 0}));  // 2 still covers 1
  ASSERT_EQ(d.action.kind, ActionKind::Grasp) << d.action.reason;
  EXPECT_EQ(d.action.grasp.segment, 2);
}

TEST(DecisionMaker, TargetAbsentSweepsInsideTheBin) {
  // A big segment high on the pile can hide a soda can lying down; the low one cannot.
  Segments segs{boxSegment(kCereal, "cereal_box", {0.06, 0.03}, 0.13, 0.10, 0.05, 0.10),
                boxSegment(kMint, "mint_box", {-0.12, -0.05}, 0.05, 0.05, 0, 0.02)};
  const TargetSpec soda{kSoda, "soda_can", Eigen::Vector3d(0.066, 0.066, 0.122)};
  const BinGeometry bin;
  const Decision d = DecisionMaker({}, bin).decide(soda, segs, OcclusionGraph{2, {}}, nullptr);
  EXPECT_EQ(d.next_object, -1);
  EXPECT_EQ(d.target, -1);
  EXPECT_TRUE(d.order.empty());
  ASSERT_EQ(d.action.kind, ActionKind::Sweep) << d.action.reason;
  ASSERT_EQ(d.hiding_places.size(), 1u);
  EXPECT_EQ(d.hiding_places[0].segment, 0);
  const SweepAction& s = d.action.sweep;
  const double margin = SweepEstimator().wallMargin();
  EXPECT_GE(margin, 0.05);
  for (const Eigen::Vector3d& p : {s.start, s.end}) {
    EXPECT_LE(std::abs(p.x()), 0.5 * bin.inner_size.x() - margin + 1e-9);
    EXPECT_LE(std::abs(p.y()), 0.5 * bin.inner_size.y() - margin + 1e-9);
    EXPECT_NEAR(p.z(), s.height, 1e-12);
  }
  // Above the can lying down, below the top of what covers it.
  EXPECT_GT(s.height, 0.066);
  EXPECT_LT(s.height, 0.10);
  EXPECT_GT((s.end - s.start).norm(), 0.05);
  // The tool comes down beside the covering segment, not on it ...
  const double gap = std::max(std::abs(s.start.x() - 0.06) - 0.065, std::abs(s.start.y() - 0.03) - 0.05);
  EXPECT_GE(gap, SweepParams().approach_gap - 1e-6) << s.start.transpose();
  // ... and the line passes through the hiding place's footprint.
  const Eigen::Vector2d c(0.06, 0.03), a = s.start.head<2>(), b = s.end.head<2>();
  const double t = std::clamp((c - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  EXPECT_LT((a + t * (b - a) - c).norm(), 0.05);
}

TEST(DecisionMaker, TargetAbsentAndNothingCanHideItIsNone) {
  Segments segs{boxSegment(kMint, "mint_box", {0.0, 0.0}, 0.095, 0.06, 0, 0.005)};
  const TargetSpec soda{kSoda, "soda_can", Eigen::Vector3d(0.066, 0.066, 0.122)};
  const Decision d = DecisionMaker().decide(soda, segs, OcclusionGraph{1, {}}, nullptr);
  EXPECT_EQ(d.action.kind, ActionKind::None);
  EXPECT_TRUE(has(d.action.reason, "nothing in the bin is high enough")) << d.action.reason;
}

TEST(DecisionMaker, TargetTooWideIsNoGraspWithTheReason) {
  Segments segs{boxSegment(kCereal, "cereal_box", {0.0, 0.0}, 0.13, 0.10, 0, 0.05)};
  const TargetSpec cereal{kCereal, "cereal_box", Eigen::Vector3d(0.13, 0.05, 0.18)};
  DecisionParams params;
  params.push_when_stuck = false;
  const Decision d = DecisionMaker({}, {}, params).decide(cereal, segs, OcclusionGraph{1, {}}, nullptr);
  EXPECT_EQ(d.target, 0);
  EXPECT_EQ(d.action.kind, ActionKind::None);
  EXPECT_TRUE(has(d.action.reason, "no grasp")) << d.action.reason;
  EXPECT_TRUE(has(d.action.reason, "too wide for the gripper")) << d.action.reason;
  EXPECT_EQ(d.order, std::vector<int>{0});
  // The rules still name what to take next; only the gripper cannot hold it.
  EXPECT_EQ(d.next_object, 0);
}

TEST(DecisionMaker, StuckTargetIsPushedThroughItsMiddle) {
  Segments segs{boxSegment(kCereal, "cereal_box", {0.05, 0.03}, 0.13, 0.10, 0, 0.05)};
  const TargetSpec cereal{kCereal, "cereal_box", Eigen::Vector3d(0.13, 0.05, 0.18)};
  const Decision d = DecisionMaker().decide(cereal, segs, OcclusionGraph{1, {}}, nullptr);
  ASSERT_EQ(d.action.kind, ActionKind::Sweep) << d.action.reason;
  EXPECT_TRUE(has(d.action.reason, "too wide for the gripper")) << d.action.reason;
  EXPECT_TRUE(has(d.action.reason, "push segment 0")) << d.action.reason;
  const SweepAction& push = d.action.sweep;
  EXPECT_NEAR(push.height, 0.025, 1e-9);  // half the box's height
  // The line crosses the box's centre and heads back toward the bin's middle.
  const Eigen::Vector3d centre(0.05, 0.03, push.height);
  const Eigen::Vector3d along = push.end - push.start;
  const double t = (centre - push.start).dot(along) / along.squaredNorm();
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 1.0);
  EXPECT_NEAR((push.start + t * along - centre).norm(), 0.0, 1e-9);
  EXPECT_LT(push.direction.head<2>().dot(Eigen::Vector2d(0.05, 0.03).normalized()), -0.5);
}

TEST(DecisionMaker, UnplannableSegmentsAreLeftForTheNext) {
  const Segments segs = twoOnTheSponge();
  const OcclusionGraph graph{3, {edge(1, 0, 300), edge(2, 0, 350)}};
  BoxOccupancy occ;
  occ.addSegments(segs);
  DecisionParams params;
  const Decision first = DecisionMaker({}, {}, params).decide(sponge(), segs, graph, &occ);
  ASSERT_EQ(first.action.kind, ActionKind::Grasp) << first.action.reason;
  const int preferred = first.action.grasp.segment;
  params.unplannable = {preferred};
  const Decision second = DecisionMaker({}, {}, params).decide(sponge(), segs, graph, &occ);
  ASSERT_EQ(second.action.kind, ActionKind::Grasp) << second.action.reason;
  EXPECT_EQ(second.action.grasp.segment, 3 - preferred);
  EXPECT_TRUE(has(joined(second.evidence), "no path")) << joined(second.evidence);
  params.unplannable = {1, 2};
  params.push_when_stuck = false;
  const Decision none = DecisionMaker({}, {}, params).decide(sponge(), segs, graph, &occ);
  EXPECT_EQ(none.action.kind, ActionKind::None);
  EXPECT_TRUE(has(none.action.reason, "no path")) << none.action.reason;
}

TEST(DecisionMaker, OutOfGraspsToTryAStuckTargetIsPushed) {
  Segments segs{boxSegment(kSponge, "sponge", {0.0, 0.0}, 0.10, 0.04, 0, 0.03)};
  const OcclusionGraph graph{1, {}};
  BoxOccupancy occ;
  occ.addSegments(segs);
  DecisionParams params;
  ASSERT_EQ(DecisionMaker({}, {}, params).decide(sponge(), segs, graph, &occ).action.kind, ActionKind::Grasp);
  params.out_of_grasps = true;
  const Decision d = DecisionMaker({}, {}, params).decide(sponge(), segs, graph, &occ);
  ASSERT_EQ(d.action.kind, ActionKind::Sweep) << d.action.reason;
  EXPECT_TRUE(has(d.action.reason, "push segment 0")) << d.action.reason;
  // Its grasps were never planned: they are not said to have no path.
  EXPECT_TRUE(has(d.action.reason, "not tried")) << d.action.reason;
  EXPECT_FALSE(has(d.action.reason, "no path")) << d.action.reason;
}

TEST(DecisionMaker, AStuckTargetAgainstAWallIsDraggedOffItInsteadOfPushed) {
  // The sponge lies 2 mm from the +y wall; out of grasps, it is dragged off the wall by its top.
  Segments segs{boxSegment(kSponge, "sponge", {0.0, 0.15 - 0.002 - 0.035}, 0.11, 0.07, 0, 0.04)};
  const OcclusionGraph graph{1, {}};
  BoxOccupancy occ;
  occ.addSegments(segs);
  DecisionParams params;
  params.out_of_grasps = true;
  const Decision d = DecisionMaker({}, {}, params).decide(sponge(), segs, graph, &occ);
  ASSERT_EQ(d.action.kind, ActionKind::Sweep) << d.action.reason;
  EXPECT_TRUE(d.action.sweep.drag);
  EXPECT_TRUE(has(d.action.reason, "drag segment 0")) << d.action.reason;
  EXPECT_LT(d.action.sweep.direction.y(), -0.99);
  // Once that drag moved nothing, the target is pushed.
  params.futile_sweeps = {d.action.sweep};
  const Decision again = DecisionMaker({}, {}, params).decide(sponge(), segs, graph, &occ);
  ASSERT_EQ(again.action.kind, ActionKind::Sweep) << again.action.reason;
  EXPECT_FALSE(again.action.sweep.drag);
  EXPECT_TRUE(has(again.action.reason, "push segment 0")) << again.action.reason;
}

TEST(DecisionMaker, AStuckTargetsNeighbourInTheFingersWayIsTakenBeforeAnyPush) {
  // A flat mint box between two standing toothpaste boxes that touch its long sides: every
  // finger that would close across it comes down on one of them. They stand free and high.
  constexpr int kToothpaste = 10;
  const double gap = 0.0305 + 0.019 + 0.001;
  Segments segs{boxSegment(kMint, "mint_box", {0.0, 0.0}, 0.095, 0.061, 0, 0.021),
                boxSegment(kToothpaste, "toothpaste_box", {0.0, gap}, 0.045, 0.038, 0, 0.19),
                boxSegment(kToothpaste, "toothpaste_box", {0.0, -gap}, 0.045, 0.038, 0, 0.19)};
  const TargetSpec mint{kMint, "mint_box", Eigen::Vector3d(0.095, 0.061, 0.021)};
  const OcclusionGraph graph{3, {}};
  BoxOccupancy occ;
  occ.addSegments(segs);
  const Decision d = DecisionMaker().decide(mint, segs, graph, &occ);
  ASSERT_EQ(d.action.kind, ActionKind::Grasp) << d.action.reason;
  EXPECT_NE(d.action.grasp.segment, 0);
  EXPECT_EQ(d.next_object, d.action.grasp.segment);
  EXPECT_TRUE(has(d.action.reason, "stands in the way of")) << d.action.reason;
  EXPECT_TRUE(has(d.action.reason, "finger blocked")) << d.action.reason;
  // Without it, the stuck target is pushed as before.
  DecisionParams params;
  params.clear_the_way_when_stuck = false;
  const Decision pushed = DecisionMaker({}, {}, params).decide(mint, segs, graph, &occ);
  EXPECT_EQ(pushed.action.kind, ActionKind::Sweep) << pushed.action.reason;
  // Out of grasps to try, nothing is grasped: the neighbours' grasps are not planned either.
  params.clear_the_way_when_stuck = true;
  params.out_of_grasps = true;
  EXPECT_NE(DecisionMaker({}, {}, params).decide(mint, segs, graph, &occ).action.kind, ActionKind::Grasp);
}

TEST(DecisionMaker, ClassMatchesByNameWhenIdIsZero) {
  Segments segs{boxSegment(0, "sponge", {0.0, 0.0}, 0.10, 0.04, 0, 0.03)};
  const Decision d = DecisionMaker().decide({0, "sponge", {}}, segs, OcclusionGraph{1, {}}, nullptr);
  EXPECT_EQ(d.target, 0);
  EXPECT_EQ(d.action.kind, ActionKind::Grasp);
}

TEST(DecisionMaker, BadGraphIndexThrows) {
  Segments segs{boxSegment(kSponge, "sponge", {0.0, 0.0}, 0.10, 0.04, 0, 0.03)};
  EXPECT_THROW(DecisionMaker().decide(sponge(), segs, OcclusionGraph{2, {edge(1, 0)}}, nullptr), std::invalid_argument);
}

TEST(DecisionMaker, TargetAbsentWithoutDimensionsThrows) {
  Segments segs{boxSegment(kMint, "mint_box", {0.0, 0.0}, 0.095, 0.06, 0, 0.02)};
  EXPECT_THROW(DecisionMaker().decide({kSoda, "soda_can", {}}, segs, OcclusionGraph{1, {}}, nullptr),
               std::invalid_argument);
}
