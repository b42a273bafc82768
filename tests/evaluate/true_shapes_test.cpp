#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "pilepick/evaluate/true_shapes.h"
#include "top_down_grasp.h"

using namespace pilepick;
using Eigen::Vector3d;

namespace {

// Closed box mesh, outward counter-clockwise triangles, each face split into a grid of
// quads so rays also cross interior triangle edges.
TriangleMesh boxMesh(const Vector3d& center, const Vector3d& size,
                     const Eigen::Quaterniond& rotation = Eigen::Quaterniond::Identity(), int cells = 2) {
  TriangleMesh m;
  // Corner and edge vertices are shared between faces, so the mesh is closed by index.
  std::map<std::tuple<int, int, int>, std::uint32_t> index;
  auto vertexAt = [&](const Vector3d& unit) {  // unit: position in [-1, 1]^3 on a 2/cells grid
    const auto key = std::make_tuple(static_cast<int>(std::lround(unit.x() * cells)), static_cast<int>(std::lround(unit.y() * cells)),
                                     static_cast<int>(std::lround(unit.z() * cells)));
    const auto [it, fresh] = index.emplace(key, static_cast<std::uint32_t>(m.vertices.size()));
    if (fresh) m.vertices.push_back((center + rotation * (0.5 * unit.cwiseProduct(size))).cast<float>());
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      // Face basis u, v with u x v = outward normal.
      Vector3d n = Vector3d::Zero();
      n[axis] = sign;
      Vector3d u = Vector3d::Zero();
      u[(axis + 1) % 3] = 1;
      const Vector3d v = n.cross(u);
      auto at = [&](int a, int b) { return vertexAt(n + (-1 + 2.0 * a / cells) * u + (-1 + 2.0 * b / cells) * v); };
      for (int b = 0; b < cells; ++b)
        for (int a = 0; a < cells; ++a) {
          m.triangles.push_back({at(a, b), at(a + 1, b), at(a + 1, b + 1)});
          m.triangles.push_back({at(a, b), at(a + 1, b + 1), at(a, b + 1)});
        }
    }
  return m;
}

// Box resting on z = z0, given its xy centre and size.
TriangleMesh block(double x, double y, double z0, double sx, double sy, double sz) {
  return boxMesh({x, y, z0 + 0.5 * sz}, {sx, sy, sz});
}

GraspCandidate topDown(const Vector3d& tip, double opening) { return pilepick::testing::topDownGrasp(tip, opening); }

const std::vector<TriangleMesh> kFloor = {boxMesh({0, 0, -0.005}, {1.0, 1.0, 0.01})};

}  // namespace

TEST(TrueShapes, BoxMeshIsClosedAndOutward) {
  const TriangleMesh m = boxMesh({0, 0, 0}, {0.1, 0.2, 0.3}, Eigen::Quaterniond::Identity(), 3);
  EXPECT_TRUE(isClosed(m));
  EXPECT_NEAR(signedVolume(m), 0.006, 1e-6);
}

TEST(TrueShapes, SampleSurfaceIsDenseAndDeterministic) {
  const TriangleMesh m = block(0, 0, 0, 0.1, 0.1, 0.1);
  const auto a = sampleSurface(m, 0.003);
  EXPECT_EQ(a, sampleSurface(m, 0.003));
  // 0.06 m^2 at 3 mm spacing is ~6700 points; edges shared by triangles repeat.
  EXPECT_GT(a.size(), 6000u);
  EXPECT_LT(a.size(), 20000u);
  // Every sample lies on the surface: on one face plane, within the box.
  for (const auto& p : a) EXPECT_NEAR((p - Vector3d(0, 0, 0.05)).cwiseAbs().maxCoeff(), 0.05, 1e-6);
  // No point of a face is farther than the spacing from a sample.
  for (double x = -0.05; x <= 0.05; x += 0.0073)
    for (double y = -0.05; y <= 0.05; y += 0.0071) {
      double best = 1;
      for (const auto& p : a) best = std::min(best, (p - Vector3d(x, y, 0.1)).norm());
      EXPECT_LT(best, 0.003) << x << " " << y;
    }
  EXPECT_THROW(sampleSurface(m, 0), std::invalid_argument);
}

TEST(TrueShapes, SampleNormalsPointOutOfTheFaceEachSampleLiesOn) {
  const TriangleMesh m = block(0, 0, 0, 0.1, 0.1, 0.1);
  std::vector<Vector3d> normals;
  const auto a = sampleSurface(m, 0.01, &normals);
  EXPECT_EQ(a, sampleSurface(m, 0.01));
  ASSERT_EQ(normals.size(), a.size());
  const Vector3d centre(0, 0, 0.05);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(normals[k].norm(), 1.0, 1e-9);
    const Vector3d off = a[k] - centre;
    // Outward, and on a face (not a corner) along that face's axis.
    EXPECT_GT(normals[k].dot(off), 0.0) << k;
    if ((off.cwiseAbs().array() > 0.0499).count() == 1) {
      Eigen::Index axis = 0;
      off.cwiseAbs().maxCoeff(&axis);
      EXPECT_NEAR(std::abs(normals[k][axis]), 1.0, 1e-9) << k;
    }
  }
}

TEST(TrueShapes, BoxOnBoxTopBlocksBottom) {
  const std::vector<TriangleMesh> pile = {block(0, 0, 0, 0.1, 0.1, 0.05), block(0.01, 0, 0.05, 0.06, 0.06, 0.04)};
  const auto d = directBlockers(pile);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0], std::vector<int>{1});
  EXPECT_TRUE(d[1].empty());
  // Sunk 4 mm into the bottom one (more than the tolerance): the bottom's top face is then
  // inside the top box, which is no reason for the bottom to block the top.
  const std::vector<TriangleMesh> sunk = {block(0, 0, 0, 0.1, 0.1, 0.05), block(0.01, 0, 0.046, 0.06, 0.06, 0.04)};
  const auto e = directBlockers(sunk);
  EXPECT_EQ(e[0], std::vector<int>{1});
  EXPECT_TRUE(e[1].empty());
}

TEST(TrueShapes, SideBySideDoNotBlock) {
  // Touching walls, the right one taller: its wall stands exactly over the left one's top
  // edge, which a naive ray test counts as "above".
  const std::vector<TriangleMesh> touching = {block(-0.025, 0, 0, 0.05, 0.05, 0.03), block(0.025, 0, 0, 0.05, 0.05, 0.06)};
  for (const auto& d : directBlockers(touching)) EXPECT_TRUE(d.empty());
  // Interpenetrating by 1 mm (less than the tolerance), as settled physics leaves them.
  const std::vector<TriangleMesh> overlapping = {block(-0.025, 0, 0, 0.05, 0.05, 0.03),
                                                 block(0.024, 0, 0, 0.05, 0.05, 0.06)};
  for (const auto& d : directBlockers(overlapping)) EXPECT_TRUE(d.empty());
  // The same turned 45 degrees about z, touching and 1 mm deep: their bounds overlap
  // widely, so only the footprint itself can tell them apart.
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(M_PI / 4, Vector3d::UnitZ()));
  const Vector3d n(std::sqrt(0.5), std::sqrt(0.5), 0);
  for (double half_gap : {0.0, -0.0005}) {
    const double d = 0.025 + half_gap;
    const std::vector<TriangleMesh> turned = {boxMesh(-d * n + Vector3d(0, 0, 0.015), {0.05, 0.05, 0.03}, turn),
                                              boxMesh(d * n + Vector3d(0, 0, 0.03), {0.05, 0.05, 0.06}, turn)};
    for (const auto& b : directBlockers(turned)) EXPECT_TRUE(b.empty()) << "half gap " << half_gap;
  }
  // With a gap.
  const std::vector<TriangleMesh> apart = {block(-0.05, 0, 0, 0.05, 0.05, 0.03), block(0.05, 0, 0, 0.05, 0.05, 0.06)};
  for (const auto& d : directBlockers(apart)) EXPECT_TRUE(d.empty());
}

TEST(TrueShapes, ThinOverhangWithinToleranceDoesNotBlock) {
  // The top box overhangs the bottom one by 1 mm only: under the tolerance.
  const std::vector<TriangleMesh> pile = {block(-0.05, 0, 0, 0.1, 0.1, 0.05), block(0.049, 0, 0.05, 0.1, 0.1, 0.03)};
  EXPECT_TRUE(directBlockers(pile)[0].empty());
  // By 10 mm it does block (and the tall one is not blocked).
  const std::vector<TriangleMesh> more = {block(-0.05, 0, 0, 0.1, 0.1, 0.05), block(0.04, 0, 0.05, 0.1, 0.1, 0.03)};
  const auto d = directBlockers(more);
  EXPECT_EQ(d[0], std::vector<int>{1});
  EXPECT_TRUE(d[1].empty());
}

TEST(TrueShapes, SeveralTolerancesAtOnceAreEachTheirOwn) {
  // The top box overhangs by 10 mm: it blocks at 2 mm of tolerance, not at 12 mm.
  const std::vector<TriangleMesh> pile = {block(-0.05, 0, 0, 0.1, 0.1, 0.05), block(0.04, 0, 0.05, 0.1, 0.1, 0.03)};
  const auto at = directBlockersAt(pile, {0.002, 0.012});
  ASSERT_EQ(at.size(), 2u);
  EXPECT_EQ(at[0], directBlockers(pile, 0.002));
  EXPECT_EQ(at[1], directBlockers(pile, 0.012));
  EXPECT_EQ(at[0][0], std::vector<int>{1});
  EXPECT_TRUE(at[1][0].empty());
  EXPECT_TRUE(directBlockersAt(pile, {}).empty());
}

TEST(TrueShapes, ChainOfThreeIsTransitive) {
  // 0 small at the bottom, 1 a plank on it reaching far right, 2 on the plank's right end
  // beyond 0's footprint: 2 blocks 0 only through 1.
  const std::vector<TriangleMesh> pile = {block(0, 0, 0, 0.04, 0.04, 0.03), block(0.06, 0, 0.03, 0.2, 0.05, 0.02),
                                          block(0.13, 0, 0.05, 0.04, 0.04, 0.03)};
  const auto d = directBlockers(pile);
  EXPECT_EQ(d[0], std::vector<int>{1});
  EXPECT_EQ(d[1], std::vector<int>{2});
  EXPECT_TRUE(d[2].empty());
  EXPECT_EQ(allBlockers(d, 0), (std::vector<int>{1, 2}));
  EXPECT_EQ(allBlockers(d, 1), std::vector<int>{2});
  EXPECT_TRUE(allBlockers(d, 2).empty());
  EXPECT_THROW(allBlockers(d, 3), std::out_of_range);
}

TEST(TrueShapes, LeaningPlankBlocksBoth) {
  // 0 (4 cm tall) and 1 (6 cm tall) apart; a tilted plank 2 rests on 0's far top edge and
  // 1's near top edge, so it rises above both of them.
  const double slope = std::atan2(0.02, 0.15);
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(-slope, Vector3d::UnitY()));
  const Vector3d bottom_mid(-0.025, 0, 0.05);  // midway between (-0.1, 0.04) and (0.05, 0.06)
  const Vector3d center = bottom_mid + tilt * Vector3d(0, 0, 0.01 + 1e-4);
  const std::vector<TriangleMesh> pile = {block(-0.075, 0, 0, 0.05, 0.05, 0.04), block(0.075, 0, 0, 0.05, 0.05, 0.06),
                                          boxMesh(center, {0.26, 0.04, 0.02}, tilt)};
  const auto d = directBlockers(pile);
  EXPECT_EQ(d[0], std::vector<int>{2});
  EXPECT_EQ(d[1], std::vector<int>{2});
  EXPECT_TRUE(d[2].empty());
}

TEST(TrueShapes, InterlockedBlockEachOther) {
  // 0 is a low slab on the left plus a high slab on the right; 1 runs between them.
  TriangleMesh staple = block(-0.05, 0, 0, 0.1, 0.05, 0.02);
  staple.append(block(0.075, 0, 0.04, 0.05, 0.05, 0.02));
  const std::vector<TriangleMesh> pile = {staple, block(0.015, 0, 0.02, 0.13, 0.05, 0.02)};
  const auto d = directBlockers(pile);
  EXPECT_EQ(d[0], std::vector<int>{1});
  EXPECT_EQ(d[1], std::vector<int>{0});
  EXPECT_EQ(allBlockers(d, 0), std::vector<int>{1});  // target left out even in a cycle
}

TEST(TrueShapes, InterlocksDoNotBlockLifting) {
  // 0 <-> 1 interlock, 2 lies on 0, and 3 -> 4 -> 5 -> 3 is a longer cycle that stays.
  const std::vector<std::vector<int>> d = {{1, 2}, {0}, {}, {5}, {3}, {4}};
  const auto lift = withoutInterlocks(d);
  EXPECT_EQ(lift[0], std::vector<int>{2});
  EXPECT_TRUE(lift[1].empty());
  EXPECT_TRUE(liftable(1, lift, {}));
  EXPECT_FALSE(liftable(0, lift, {}));
  EXPECT_EQ(lift[3], std::vector<int>{5});
  EXPECT_EQ(lift[4], std::vector<int>{3});
  EXPECT_THROW(withoutInterlocks({{1}}), std::out_of_range);
}

TEST(TrueShapes, LiftableAfterRemoval) {
  const std::vector<TriangleMesh> pile = {block(0, 0, 0, 0.1, 0.1, 0.05), block(0, 0, 0.05, 0.06, 0.06, 0.04)};
  const auto d = directBlockers(pile);
  EXPECT_FALSE(liftable(0, d, {0, 0}));
  EXPECT_TRUE(liftable(1, d, {0, 0}));
  EXPECT_TRUE(liftable(0, d, {0, 1}));
  EXPECT_FALSE(liftable(0, d, {}));  // missing entries: not removed
  EXPECT_THROW(liftable(2, d, {0, 0}), std::out_of_range);
}

TEST(TrueShapes, GraspAcrossBoxIsValid) {
  const GripperModel gripper;
  const std::vector<TriangleMesh> objects = {block(0, 0, 0, 0.05, 0.05, 0.05)};
  const GraspCheck c = checkGrasp(topDown({0, 0, 0.01}, 0.08), gripper, 0, objects, kFloor);
  EXPECT_TRUE(c.closes) << c.reason;
  EXPECT_FALSE(c.collides) << c.reason;
  EXPECT_TRUE(c.valid());
  EXPECT_EQ(c.colliding_object, -1);
  EXPECT_TRUE(c.reason.empty());
  EXPECT_GT(c.points_between, 0);
  EXPECT_NEAR(c.extent, 0.05, 1e-4);
}

TEST(TrueShapes, GraspWithNeighbourUnderFingerCollides) {
  const GripperModel gripper;
  // The +x finger spans x 0.04..0.05; the neighbour 0.045..0.095.
  const std::vector<TriangleMesh> objects = {block(0, 0, 0, 0.05, 0.05, 0.05), block(0.2, 0, 0, 0.05, 0.05, 0.05),
                                             block(0.07, 0, 0, 0.05, 0.05, 0.05)};
  const GraspCheck c = checkGrasp(topDown({0, 0, 0.01}, 0.08), gripper, 0, objects, kFloor);
  EXPECT_TRUE(c.closes);
  EXPECT_TRUE(c.collides);
  EXPECT_FALSE(c.valid());
  EXPECT_EQ(c.colliding_object, 2);
  EXPECT_NE(c.reason.find("+x finger"), std::string::npos) << c.reason;
  // Moved out of the finger's way (1 cm beyond it) it no longer collides.
  const std::vector<TriangleMesh> clear = {objects[0], objects[1], block(0.085, 0, 0, 0.05, 0.05, 0.05)};
  EXPECT_TRUE(checkGrasp(topDown({0, 0, 0.01}, 0.08), gripper, 0, clear, kFloor).valid());
}

TEST(TrueShapes, GraspNarrowerThanObjectCutsIt) {
  const GripperModel gripper;
  const std::vector<TriangleMesh> objects = {block(0, 0, 0, 0.05, 0.05, 0.05)};
  const GraspCheck c = checkGrasp(topDown({0, 0, 0.01}, 0.04), gripper, 0, objects, kFloor);
  EXPECT_FALSE(c.closes);
  EXPECT_TRUE(c.collides);
  EXPECT_EQ(c.colliding_object, 0);
  EXPECT_GT(c.extent, 0.04);
  EXPECT_FALSE(c.valid());
}

TEST(TrueShapes, GraspInAirDoesNotClose) {
  const GripperModel gripper;
  const std::vector<TriangleMesh> objects = {block(0, 0, 0, 0.05, 0.05, 0.05)};
  const GraspCheck c = checkGrasp(topDown({0.3, 0, 0.01}, 0.08), gripper, 0, objects, kFloor);
  EXPECT_FALSE(c.closes);
  EXPECT_FALSE(c.collides);
  EXPECT_EQ(c.points_between, 0);
  EXPECT_FALSE(c.valid());
  // Above the box, the fingertips short of its top: nothing between the jaws either.
  EXPECT_FALSE(checkGrasp(topDown({0, 0, 0.06}, 0.08), gripper, 0, objects, kFloor).closes);
}

TEST(TrueShapes, GraspIntoFloorCollidesWithObstacle) {
  const GripperModel gripper;
  const std::vector<TriangleMesh> objects = {block(0, 0, 0, 0.05, 0.05, 0.05)};
  const GraspCheck c = checkGrasp(topDown({0, 0, -0.003}, 0.08), gripper, 0, objects, kFloor);
  EXPECT_TRUE(c.closes);
  EXPECT_TRUE(c.collides);
  EXPECT_EQ(c.colliding_object, -2);
}

TEST(TrueShapes, FingersBuriedInsideObjectCollide) {
  // Fingers and palm wholly inside a large box: no surface sample falls in them.
  const GripperModel gripper;
  const std::vector<TriangleMesh> objects = {block(0, 0, 0, 0.05, 0.05, 0.05), block(0.3, 0, 0, 0.3, 0.3, 0.2)};
  const GraspCheck c = checkGrasp(topDown({0.3, 0, 0.05}, 0.08), gripper, 1, objects, kFloor);
  EXPECT_TRUE(c.collides) << c.reason;
  EXPECT_EQ(c.colliding_object, 1);
  EXPECT_FALSE(c.closes);
}

TEST(TrueShapes, GraspOpeningBeyondGripperIsRejected) {
  const GripperModel gripper;
  const std::vector<TriangleMesh> objects = {block(0, 0, 0, 0.05, 0.05, 0.05)};
  const GraspCheck c = checkGrasp(topDown({0, 0, 0.01}, 0.1), gripper, 0, objects, kFloor);
  EXPECT_FALSE(c.closes);
  EXPECT_THROW(checkGrasp(topDown({0, 0, 0.01}, 0.08), gripper, 1, objects, kFloor), std::out_of_range);
}

TEST(TrueShapes, RightPickIsFreeAndTheTargetOrInItsWay) {
  // A box (0, the target class) under a plank (1) whose far end carries a can (2); a cup
  // (3) stands apart; 4 and 5 interlock, 5 of the target class too.
  const std::vector<std::string> classes = {"box", "plank", "can", "cup", "staple", "box"};
  const std::vector<std::vector<int>> direct = {{1}, {2}, {}, {}, {5}, {4}};
  const auto lift = withoutInterlocks(direct);
  EXPECT_FALSE(rightPick(0, classes, "box", direct, lift));  // the plank is on it
  EXPECT_FALSE(rightPick(1, classes, "box", direct, lift));  // the can is on the plank
  EXPECT_TRUE(rightPick(2, classes, "box", direct, lift));   // free, and in the way through the plank
  EXPECT_FALSE(rightPick(3, classes, "box", direct, lift));  // free, but in nobody's way
  EXPECT_TRUE(rightPick(5, classes, "box", direct, lift));   // interlocked: either may go first
  EXPECT_TRUE(rightPick(4, classes, "box", direct, lift));   // ... and 4 reaches over box 5
  EXPECT_TRUE(rightPick(3, classes, "cup", direct, lift));
  EXPECT_FALSE(rightPick(-1, classes, "box", direct, lift));  // no true object
  EXPECT_THROW(rightPick(6, classes, "box", direct, lift), std::out_of_range);
}
