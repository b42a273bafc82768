// Grasp candidates: the narrow side, the width limit, fingers against neighbours and walls.
#include <gtest/gtest.h>

#include <algorithm>

#include "pile_builder.h"
#include "pilepick/core/grasp_check.h"
#include "pilepick/decision/grasp_estimator.h"
#include "pilepick/scene/shapes.h"

using namespace pilepick;
using namespace pilepick::testing;

namespace {

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

}  // namespace

TEST(GraspEstimator, ClosesAcrossTheNarrowSideNearTheTop) {
  // 100 x 40 mm, turned 30 degrees.
  const Segment s = boxSegment(1, "box", {0.02, -0.01}, 0.10, 0.04, 0, 0.03, 0.5236);
  const auto candidates = GraspEstimator().estimate(s, 0, nullptr);
  const GraspCandidate* best = bestGrasp(candidates);
  ASSERT_NE(best, nullptr) << rejectionSummary(candidates);
  EXPECT_NEAR(best->width, 0.04, 1e-6);
  // Nothing around it: the jaws open the widest extra beyond width + margin.
  EXPECT_NEAR(best->opening, 0.04 + GraspParams{}.opening_margin + GraspParams{}.extra_openings.front(), 1e-6);
  EXPECT_NEAR(best->angle, 0.0, 1e-12);
  const Eigen::Vector3d across(-std::sin(0.5236), std::cos(0.5236), 0);
  EXPECT_NEAR(std::abs(best->pose.linear().col(0).dot(across)), 1.0, 1e-6);
  EXPECT_NEAR(best->pose.translation().head<2>().x(), 0.02, 1e-6);
  EXPECT_NEAR(best->pose.translation().z(), 0.03 - 0.025, 1e-6);
  EXPECT_NEAR(best->depth, 0.025, 1e-12);
  EXPECT_NEAR(best->centrality, 1.0, 1e-6);
  EXPECT_GT(best->score, 0.8);
  // Along the 100 mm side it is too wide: those candidates say so.
  EXPECT_TRUE(std::any_of(candidates.begin(), candidates.end(), [](const GraspCandidate& c) {
    return startsWith(c.rejection, "too wide for the gripper: needs a 110.0 mm opening");
  }));
  // Feasible ones come first, best first.
  for (std::size_t k = 1; k < candidates.size(); ++k) {
    if (!candidates[k].feasible) continue;
    EXPECT_TRUE(candidates[k - 1].feasible);
    EXPECT_GE(candidates[k - 1].score, candidates[k].score);
  }
}

TEST(GraspEstimator, TooWideForTheGripperIsRejectedEverywhere) {
  const Segment s = boxSegment(1, "box", {0, 0}, 0.13, 0.10, 0, 0.05);
  const auto candidates = GraspEstimator().estimate(s, 0, nullptr);
  ASSERT_FALSE(candidates.empty());
  EXPECT_EQ(bestGrasp(candidates), nullptr);
  for (const auto& c : candidates) EXPECT_TRUE(startsWith(c.rejection, "too wide for the gripper")) << c.rejection;
  EXPECT_EQ(rejectionSummary(candidates).find(std::to_string(candidates.size()) + " candidates rejected: too wide"), 0u)
      << rejectionSummary(candidates);
}

TEST(GraspEstimator, AnObjectAlmostAsWideAsTheJawsIsTakenWideOpenWithTheLeastMargin) {
  const GraspParams params;
  const double max = GripperModel{}.max_opening;
  // 75 x 75 mm: width + full margin is 85 mm, past the 80 mm the jaws open; 2.5 mm a side is left.
  const Segment fits = boxSegment(1, "box", {0, 0}, 0.075, 0.075, 0, 0.05);
  const auto taken = GraspEstimator().estimate(fits, 0, nullptr);
  const GraspCandidate* best = bestGrasp(taken);
  ASSERT_NE(best, nullptr) << rejectionSummary(taken);
  EXPECT_NEAR(best->width, 0.075, 1e-6);
  EXPECT_DOUBLE_EQ(best->opening, max);
  EXPECT_GT(best->width + params.opening_margin, max);
  // 1 mm less than the least margin: rejected.
  const double too_wide = max - params.min_opening_margin + 0.001;
  const Segment wide = boxSegment(1, "box", {0, 0}, too_wide, too_wide, 0, 0.05);
  const auto none = GraspEstimator().estimate(wide, 0, nullptr);
  EXPECT_EQ(bestGrasp(none), nullptr) << rejectionSummary(none);
}

TEST(GraspEstimator, ABiggerGripperTakesWhatTheReferenceOneCannot) {
  const Segment s = boxSegment(1, "box", {0, 0}, 0.13, 0.10, 0, 0.05);
  GripperModel wide;
  wide.max_opening = 0.12;
  wide.palm_width = 0.14;
  const auto candidates = GraspEstimator(wide).estimate(s, 0, nullptr);
  EXPECT_NE(bestGrasp(candidates), nullptr) << rejectionSummary(candidates);
}

TEST(GraspEstimator, FingerBlockedByANeighbourPicksAnotherCandidate) {
  Segments segs{boxSegment(1, "target", {0, 0}, 0.10, 0.04, 0, 0.03),
                boxSegment(2, "post", {0, 0.04}, 0.02, 0.02, 0, 0.05)};  // up to below the palm
  BoxOccupancy occ;
  occ.addSegments(segs);
  const auto candidates = GraspEstimator().estimate(segs[0], 0, &occ);
  // The first candidate made (centre, narrow side) has a finger in the post.
  const auto centre = std::find_if(candidates.begin(), candidates.end(), [](const GraspCandidate& c) {
    return c.angle == 0 && c.pose.translation().head<2>().norm() < 1e-6;
  });
  ASSERT_NE(centre, candidates.end());
  EXPECT_FALSE(centre->feasible);
  EXPECT_TRUE(startsWith(centre->rejection, "finger blocked: the finger on the ")) << centre->rejection;
  EXPECT_EQ(centre->colliders, std::vector<int>{1});  // the post is what is in the way
  const GraspCandidate* best = bestGrasp(candidates);
  ASSERT_NE(best, nullptr) << rejectionSummary(candidates);
  EXPECT_GT(best->pose.translation().head<2>().norm(), 0.01);
  // Its fingers really are clear of the post.
  GripperModel g;
  EXPECT_FALSE(occ.blocked(g.fingerBox(best->pose, best->opening, +1), 0));
  EXPECT_FALSE(occ.blocked(g.fingerBox(best->pose, best->opening, -1), 0));
  // Without the post the centre wins.
  BoxOccupancy alone;
  alone.add(segs[0].full_box, 0);
  const auto free = GraspEstimator().estimate(segs[0], 0, &alone);
  ASSERT_NE(bestGrasp(free), nullptr);
  EXPECT_LT(bestGrasp(free)->pose.translation().head<2>().norm(), 1e-6);
}

TEST(GraspEstimator, OpensWiderOnlyWhereTheFingersStayFree) {
  // 100 x 40 mm box, closing along y; posts on both sides 7 mm beyond the needed opening's
  // fingers: +10 mm of extra opening fits, +20 mm does not.
  const Segment box = boxSegment(1, "box", {0, 0}, 0.10, 0.04, 0, 0.03);
  const GripperModel g;
  const double needed = 0.04 + GraspParams{}.opening_margin;
  const double post_y = 0.5 * needed + g.finger_thickness + 0.007 + 0.01;  // post centre, 2 cm wide
  BoxOccupancy occ;
  occ.add(box.full_box, 0);
  occ.add(aabb({-0.3, post_y - 0.01, 0}, {0.3, post_y + 0.01, 0.2}), 1);
  occ.add(aabb({-0.3, -post_y - 0.01, 0}, {0.3, -post_y + 0.01, 0.2}), 2);
  const auto candidates = GraspEstimator().estimate(box, 0, &occ);
  const GraspCandidate* best = bestGrasp(candidates);
  ASSERT_NE(best, nullptr) << rejectionSummary(candidates);
  EXPECT_NEAR(best->opening, needed + 0.010, 1e-6);
  EXPECT_FALSE(occ.blocked(g.fingerBox(best->pose, best->opening, +1), 0));
  EXPECT_FALSE(occ.blocked(g.fingerBox(best->pose, best->opening, -1), 0));
  // Without extras the opening is what the width needs.
  GraspParams plain;
  plain.extra_openings.clear();
  const auto tight_candidates = GraspEstimator(g, BinGeometry{}, plain).estimate(box, 0, &occ);
  const GraspCandidate* tight = bestGrasp(tight_candidates);
  ASSERT_NE(tight, nullptr);
  EXPECT_NEAR(tight->opening, needed, 1e-6);
}

TEST(GraspEstimator, OwnVoxelsAreIgnoredOthersAreNot) {
  const Segment s = boxSegment(1, "box", {0, 0}, 0.10, 0.04, 0, 0.03);
  BoxOccupancy occ;
  occ.add(aabb({-0.1, -0.1, 0}, {0.1, 0.1, 0.2}), 0);  // a blob the occupancy says is segment 0
  const auto as_itself = GraspEstimator().estimate(s, 0, &occ);
  EXPECT_NE(bestGrasp(as_itself), nullptr);
  const auto as_other = GraspEstimator().estimate(s, 1, &occ);
  EXPECT_EQ(bestGrasp(as_other), nullptr);
  for (const auto& c : as_itself) EXPECT_TRUE(c.colliders.empty());
  for (const auto& c : as_other) {
    if (startsWith(c.rejection, "finger blocked")) {
      EXPECT_EQ(c.colliders, std::vector<int>{0});
    }
  }
  EXPECT_NE(rejectionSummary(as_other).find("finger blocked"), std::string::npos);
}

TEST(GraspEstimator, PalmAndApproachAreChecked) {
  const Segment s = boxSegment(1, "box", {0, 0}, 0.10, 0.04, 0, 0.03);
  BoxOccupancy palm, approach;
  palm.add(aabb({-0.3, -0.3, 0.070}, {0.3, 0.3, 0.080}));      // where the palm ends up
  approach.add(aabb({-0.3, -0.3, 0.120}, {0.3, 0.3, 0.130}));  // above it
  const auto p = GraspEstimator().estimate(s, 0, &palm);
  const auto a = GraspEstimator().estimate(s, 0, &approach);
  EXPECT_TRUE(startsWith(p.front().rejection, "palm blocked")) << p.front().rejection;
  EXPECT_TRUE(startsWith(a.front().rejection, "approach blocked")) << a.front().rejection;
}

TEST(GraspEstimator, FingersMayNotHitTheBinWall) {
  // 40 mm wide across x, 4 mm from the +x wall: the outer finger would be in the wall.
  const Segment s = boxSegment(1, "box", {0.176, 0}, 0.10, 0.04, 0, 0.03, 1.5708);
  const auto candidates = GraspEstimator().estimate(s, 0, nullptr);
  EXPECT_EQ(bestGrasp(candidates), nullptr);
  EXPECT_NE(rejectionSummary(candidates).find("bin collision"), std::string::npos) << rejectionSummary(candidates);
}

TEST(GraspEstimator, FewPointsOrFlatAreRejectedWithTheReason) {
  Segment hidden = boxSegment(1, "box", {0, 0}, 0.10, 0.04, 0, 0.03);
  hidden.points.resize(3);
  const auto h = GraspEstimator().estimate(hidden, 0, nullptr);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_TRUE(startsWith(h[0].rejection, "too few points")) << h[0].rejection;
  const Segment flat = boxSegment(1, "card", {0, 0}, 0.10, 0.04, 0, 0.004);
  const auto f = GraspEstimator().estimate(flat, 0, nullptr);
  EXPECT_EQ(bestGrasp(f), nullptr);
  EXPECT_TRUE(startsWith(f.front().rejection, "too flat")) << f.front().rejection;
}

TEST(GraspEstimator, PartlyHiddenObjectIsMeasuredByItsFullBox) {
  // Only a 28 mm wide strip of a 65 mm wide object is seen: the opening must fit 65 mm.
  Segment s = boxSegment(1, "box", {0, 0}, 0.10, 0.065, 0, 0.03);
  s.points.erase(std::remove_if(s.points.begin(), s.points.end(), [](const Eigen::Vector3f& p) { return p.y() > -0.005; }),
                 s.points.end());
  s.hidden_fraction = 0.55;
  s.centroid = Eigen::Vector3d(0, -0.02, 0.03);
  const auto candidates = GraspEstimator().estimate(s, 0, nullptr);
  ASSERT_NE(bestGrasp(candidates), nullptr) << rejectionSummary(candidates);
  for (const auto& c : candidates) {
    if (c.feasible) {
      EXPECT_GE(c.width, 0.065 - 1e-6);
    }
  }
  s.hidden_fraction = 0;  // believed whole: the seen strip is all there is
  const auto seen = GraspEstimator().estimate(s, 0, nullptr);
  const GraspCandidate* narrow = bestGrasp(seen);
  ASSERT_NE(narrow, nullptr);
  EXPECT_LT(narrow->width, 0.04);
}

TEST(GraspEstimator, FullBoxWithoutHeightFallsBackToTheFloor) {
  // Fusion without a support height puts the full box's bottom at the lowest visible point:
  // a flat top gives a box with no height, which says nothing of what the object rests on.
  Segment s = boxSegment(1, "box", {0, 0}, 0.10, 0.04, 0, 0.03);
  s.full_box.center.z() = 0.03;
  s.full_box.size.z() = 0;
  const auto candidates = GraspEstimator().estimate(s, 0, nullptr);
  const GraspCandidate* best = bestGrasp(candidates);
  ASSERT_NE(best, nullptr) << rejectionSummary(candidates);
  EXPECT_NEAR(best->depth, 0.025, 1e-12);
}

TEST(GraspEstimator, ABowlTooWideToSpanIsTakenByItsWall) {
  // A bowl seen from above: a rim 120 mm across with a 4 mm wall at 50 mm, its inside
  // floor 45 mm below. Across the whole bowl the jaws cannot open wide enough; across
  // one wall they can.
  Segment bowl;
  bowl.class_name = "bowl";
  for (int k = 0; k < 720; ++k) {
    const double phi = k * M_PI / 360;
    for (const double r : {0.056, 0.058, 0.060})
      bowl.points.emplace_back(static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)), 0.05f);
    for (const double r : {0.0, 0.015, 0.03, 0.045})
      bowl.points.emplace_back(static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)), 0.005f);
  }
  bowl.normals.assign(bowl.points.size(), Eigen::Vector3f::UnitZ());
  bowl.centroid = Eigen::Vector3d(0, 0, 0.03);
  bowl.top = Eigen::Vector3d(0.06, 0, 0.05);
  bowl.full_box.center = {0, 0, 0.025};
  bowl.full_box.size = {0.12, 0.12, 0.05};
  const auto candidates = GraspEstimator().estimate(bowl, 0, nullptr);
  const GraspCandidate* best = bestGrasp(candidates);
  ASSERT_NE(best, nullptr) << rejectionSummary(candidates);
  EXPECT_LT(best->width, 0.01);
  // The jaws straddle the wall: their centre lies on the rim, not over the cavity.
  EXPECT_NEAR(best->pose.translation().head<2>().norm(), 0.058, 0.004);
  EXPECT_TRUE(std::any_of(candidates.begin(), candidates.end(), [](const GraspCandidate& c) {
    return c.rejection.rfind("too wide for the gripper", 0) == 0;
  })) << "across the whole bowl the jaws cannot open wide enough";
}

namespace {

GripperModel withCup() {
  GripperModel g;
  g.suction.diameter = 0.030;
  return g;
}

// The upper half of a cylinder lying along x, as the camera sees it from above.
Segment lyingCylinder(double radius, double length) {
  Segment s;
  s.class_id = 2;
  s.class_name = "can";
  for (double x = -0.5 * length; x <= 0.5 * length + 1e-9; x += 0.003)
    for (double a = -1.4; a <= 1.4 + 1e-9; a += 0.003 / radius) {
      s.points.emplace_back(static_cast<float>(x), static_cast<float>(radius * std::sin(a)),
                            static_cast<float>(radius + radius * std::cos(a)));
      s.normals.emplace_back(0.f, static_cast<float>(std::sin(a)), static_cast<float>(std::cos(a)));
    }
  s.centroid = Eigen::Vector3d(0, 0, 1.6 * radius);
  s.top = Eigen::Vector3d(0, 0, 2 * radius);
  return s;
}

// A box segment whose seen face is turned `tilt` about world x.
Segment tiltedFace(double tilt) {
  Segment s = boxSegment(1, "box", {0, 0}, 0.10, 0.10, 0, 0.05);
  const Eigen::AngleAxisd turn(tilt, Eigen::Vector3d::UnitX());
  for (auto& p : s.points) p = (turn * (p.cast<double>() - Eigen::Vector3d(0, 0, 0.05)) + Eigen::Vector3d(0, 0, 0.08)).cast<float>();
  for (auto& n : s.normals) n = (turn * n.cast<double>()).cast<float>();
  s.centroid = Eigen::Vector3d(0, 0, 0.08);
  s.top = s.centroid;
  s.full_box = OrientedBox{};
  return s;
}

}  // namespace

TEST(GraspEstimator, TheSuctionCupTakesAFaceTooWideForTheJaws) {
  const Segment s = boxSegment(1, "box", {0, 0}, 0.13, 0.10, 0, 0.05);
  const auto candidates = GraspEstimator(withCup()).estimate(s, 0, nullptr);
  const GraspCandidate* best = bestGrasp(candidates);
  ASSERT_NE(best, nullptr) << rejectionSummary(candidates);
  EXPECT_EQ(best->tool, Tool::Suction);
  EXPECT_NEAR(best->pose.translation().z(), 0.05, 1e-4);  // the lip on the face
  EXPECT_NEAR(best->pose.linear().col(2).dot(-Eigen::Vector3d::UnitZ()), 1.0, 1e-6);
  EXPECT_EQ(best->opening, 0);
  // Kept apart: no two suction candidates within a cup's radius.
  for (const auto& a : candidates)
    for (const auto& b : candidates)
      if (&a != &b && a.feasible && b.feasible)
        EXPECT_GE((a.pose.translation() - b.pose.translation()).norm(), 0.015 - 1e-9);
  // Without a cup only the jaws' rejections remain.
  const auto jaws_only = GraspEstimator().estimate(s, 0, nullptr);
  EXPECT_EQ(bestGrasp(jaws_only), nullptr);
}

TEST(GraspEstimator, AStrayPointFarOffLeavesTheCupsCandidatesAsTheyWere) {
  const Segment s = boxSegment(1, "box", {0, 0}, 0.13, 0.10, 0, 0.05);
  Segment stray = s;
  stray.points.push_back(Eigen::Vector3f(4000.f, -3000.f, 0.05f));  // millions of cells away
  stray.normals.push_back(Eigen::Vector3f::UnitZ());
  const auto suction = [](const std::vector<GraspCandidate>& all) {
    std::vector<Eigen::Vector3d> out;
    for (const auto& c : all)
      if (c.tool == Tool::Suction && c.feasible) out.push_back(c.pose.translation());
    return out;
  };
  const auto clean = suction(GraspEstimator(withCup()).estimate(s, 0, nullptr));
  const auto with_stray = suction(GraspEstimator(withCup()).estimate(stray, 0, nullptr));
  ASSERT_FALSE(clean.empty());
  ASSERT_EQ(with_stray.size(), clean.size());
  for (std::size_t k = 0; k < clean.size(); ++k) EXPECT_LT((with_stray[k] - clean[k]).norm(), 1e-9);
}

TEST(GraspEstimator, TheJawsComeFirstWhereBothCanTakeIt) {
  const Segment s = boxSegment(1, "box", {0, 0}, 0.10, 0.04, 0, 0.03);
  const auto candidates = GraspEstimator(withCup()).estimate(s, 0, nullptr);
  ASSERT_NE(bestGrasp(candidates), nullptr);
  EXPECT_EQ(bestGrasp(candidates)->tool, Tool::Jaws);
  EXPECT_TRUE(std::any_of(candidates.begin(), candidates.end(),
                          [](const GraspCandidate& c) { return c.feasible && c.tool == Tool::Suction; }));
}

TEST(GraspEstimator, NoSuctionOnACansCurvedSide) {
  const auto candidates = GraspEstimator(withCup()).estimate(lyingCylinder(0.033, 0.12), 0, nullptr);
  bool no_seal = false;  // near the top; the flanks are too steep besides
  for (const auto& c : candidates)
    if (c.tool == Tool::Suction) {
      EXPECT_FALSE(c.feasible);
      no_seal |= startsWith(c.rejection, "no seal: the surface leaves the lip by");
    }
  EXPECT_TRUE(no_seal);
  // Its jaws grasp is still there: 66 mm across.
  ASSERT_NE(bestGrasp(candidates), nullptr);
  EXPECT_EQ(bestGrasp(candidates)->tool, Tool::Jaws);
}

TEST(GraspEstimator, TheCupComesInAlongATiltedFacesNormalUpToItsLimit) {
  const GraspEstimator estimator(withCup());
  const auto at30 = estimator.estimate(tiltedFace(0.5236), 0, nullptr);
  const GraspCandidate* best = nullptr;
  for (const auto& c : at30)
    if (c.feasible && c.tool == Tool::Suction && !best) best = &c;
  ASSERT_NE(best, nullptr) << rejectionSummary(at30);
  const Eigen::Vector3d normal = Eigen::AngleAxisd(0.5236, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(best->pose.linear().col(2).dot(-normal), 1.0, 1e-4);
  const auto at70 = estimator.estimate(tiltedFace(1.2217), 0, nullptr);
  for (const auto& c : at70)
    if (c.tool == Tool::Suction) {
      EXPECT_FALSE(c.feasible);
      EXPECT_TRUE(startsWith(c.rejection, "too steep for suction: the face turns 70 deg")) << c.rejection;
    }
}

TEST(GraspEstimator, ANeighbourOverTheFaceBlocksTheCupThere) {
  Segments segs{boxSegment(1, "wide", {0, 0}, 0.13, 0.10, 0, 0.05), boxSegment(2, "post", {0, 0}, 0.02, 0.02, 0.05, 0.12)};
  hideUnder(segs[0], segs[1]);
  BoxOccupancy occ;
  occ.addSegments(segs);
  const auto candidates = GraspEstimator(withCup()).estimate(segs[0], 0, &occ);
  const GraspCandidate* best = bestGrasp(candidates);
  ASSERT_NE(best, nullptr) << rejectionSummary(candidates);
  EXPECT_EQ(best->tool, Tool::Suction);
  // The cup and the hand behind it stay clear of the post.
  for (const OrientedBox& box : withCup().boxes(best->pose, 0, Tool::Suction)) EXPECT_FALSE(occ.blocked(box, 0));
}

TEST(GraspEstimator, ACanAgainstTheWallIsTakenLeaningAwayFromIt) {
  // A 66 mm can lying along x, 2 mm from the +y wall: across it the outer finger is in the
  // wall, along it the can is too long. Leaned away from the wall, the finger on the wall's
  // side comes in high over the can's shoulder.
  const double r = 0.033, wall_y = 0.15;
  Segment s = lyingCylinder(r, 0.12);
  const Eigen::Vector3d shift(0, wall_y - r - 0.002, 0);
  for (auto& p : s.points) p += shift.cast<float>();
  s.centroid += shift;
  s.top += shift;
  s.full_box.center = shift + Eigen::Vector3d(0, 0, r);
  s.full_box.size = {0.12, 2 * r, 2 * r};

  GripperModel upright;
  upright.jaws_max_tilt = 0;
  const auto top_down = GraspEstimator(upright).estimate(s, 0, nullptr);
  EXPECT_EQ(bestGrasp(top_down), nullptr);
  EXPECT_NE(rejectionSummary(top_down).find("bin collision"), std::string::npos) << rejectionSummary(top_down);

  const GripperModel gripper;
  const auto candidates = GraspEstimator(gripper).estimate(s, 0, nullptr);
  const GraspCandidate* best = bestGrasp(candidates);
  ASSERT_NE(best, nullptr) << rejectionSummary(candidates);
  EXPECT_EQ(best->tool, Tool::Jaws);
  const Eigen::Vector3d approach = best->pose.linear().col(2);
  EXPECT_LT(-approach.z(), std::cos(0.3)) << "not leaned";
  EXPECT_LT(gripper.palmBox(best->pose).center.y(), best->pose.translation().y() - 0.02) << "the palm leans towards the wall";

  // It holds on the true can, clear of the wall and the floor.
  const Eigen::Isometry3d lying = Eigen::Translation3d(shift + Eigen::Vector3d(0, 0, r)) *
                                  Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY());
  const TriangleMesh can = transformed(shapes::cylinder(r, 0.12, 48), lying);
  const TriangleMesh wall = transformed(shapes::box(0.40, 0.01, 0.15), Eigen::Isometry3d(Eigen::Translation3d(0, wall_y + 0.005, 0.075)));
  const TriangleMesh floor = transformed(shapes::box(0.40, 0.30, 0.01), Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.005)));
  const GraspCheck check = checkGrasp(*best, gripper, 0, {can}, {wall, floor});
  EXPECT_TRUE(check.valid()) << check.reason;
}
