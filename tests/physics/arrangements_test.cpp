// Piles as people leave them: nested, stacked and standing objects settle where they were
// put, leaning ones start against a wall, all deterministically, without interpenetrating.
#include <gtest/gtest.h>

#include <cmath>

#include "catalog_objects.h"
#include "pilepick/physics/arrangements.h"
#include "pilepick/physics/pile_simulator.h"
#include "pilepick/scene/catalog.h"

using namespace pilepick;

namespace {

const Catalog& catalog() { return pilepick::testing::projectCatalog(); }

DropReport settled(const std::vector<std::string>& classes, const Arrangements& shares, std::uint64_t seed,
                   ArrangedPile* arranged = nullptr) {
  return dropArrangedPile(Bin{}, catalog(), classes, shares, seed, arranged);
}

const SceneObject& find(const DropReport& r, const std::string& name) {
  for (const SceneObject& o : r.objects)
    if (o.class_name == name) return o;
  throw std::runtime_error("no " + name);
}

double tiltDeg(const SceneObject& o) { return std::acos(std::clamp(o.pose.linear().col(2).z(), -1.0, 1.0)) * 180 / M_PI; }

}  // namespace

TEST(Arrangements, ACupPutInABowlSettlesInIt) {
  ArrangedPile a;
  const DropReport r = settled({"bowl", "cup"}, {0, 1, 0, 0}, 4, &a);
  EXPECT_EQ(a.nested, 2);
  EXPECT_TRUE(a.to_drop.empty());
  const SceneObject &bowl = find(r, "bowl"), &cup = find(r, "cup");
  EXPECT_LT(tiltDeg(bowl), 5);
  EXPECT_LT(tiltDeg(cup), 10);
  EXPECT_LT((cup.pose.translation() - bowl.pose.translation()).head<2>().norm(), 0.045);
  // The cup's bottom lies in the bowl, above the floor.
  EXPECT_GT(bounds(objectMesh(cup, catalog())).min().z(), 0.002);
  EXPECT_LE(r.max_penetration, 0.002);
}

TEST(Arrangements, ACanFitsAMugAndATunaCanNoCup) {
  ArrangedPile a;
  const DropReport r = settled({"mug", "soda_can"}, {0, 1, 0, 0}, 2, &a);
  EXPECT_EQ(a.nested, 2);
  EXPECT_LE(r.max_penetration, 0.002);
  EXPECT_GT(bounds(objectMesh(find(r, "soda_can"), catalog())).min().z(), 0.002);  // on the mug's floor, not the bin's
  settled({"cup", "tuna_can"}, {0, 1, 0, 0}, 2, &a);
  EXPECT_EQ(a.nested, 0);  // 86 mm across, the cup's rim 74 mm inside
  EXPECT_EQ(a.to_drop.size(), 2u);
}

TEST(Arrangements, StandingStackedAndLeaningObjectsStayAsPut) {
  ArrangedPile a;
  const DropReport up = settled({"chips_can", "cereal_box", "shampoo_bottle"}, {1, 0, 0, 0}, 9, &a);
  EXPECT_EQ(a.upright, 3);
  for (const SceneObject& o : up.objects) EXPECT_LT(tiltDeg(o), 5) << o.class_name;

  const DropReport stack = settled({"sponge", "mint_box"}, {0, 0, 1, 0}, 5, &a);
  EXPECT_EQ(a.stacked, 2);
  const double base_top = std::max(bounds(objectMesh(stack.objects[0], catalog())).max().z(),
                                   bounds(objectMesh(stack.objects[1], catalog())).max().z());
  const double lowest_bottom = std::max(bounds(objectMesh(stack.objects[0], catalog())).min().z(),
                                        bounds(objectMesh(stack.objects[1], catalog())).min().z());
  EXPECT_GT(lowest_bottom, 0.015);  // one of them rests on the other
  EXPECT_GT(base_top, 0.05);

  // In the 15 cm bin a tall box would lean over the rim, or slide down the wall: it stands.
  settled({"cereal_box"}, {0, 0, 0, 1}, 6, &a);
  EXPECT_EQ(a.leaning, 0);
  // A can is put against a wall, tilted; whether it stays is Bullet's to say (a can on its
  // rim often rolls off), but it stays in the bin.
  const DropReport lean = settled({"soda_can"}, {0, 0, 0, 1}, 6, &a);
  ASSERT_EQ(a.leaning, 1);
  const SceneObject& can = a.placed.front();
  EXPECT_GT(tiltDeg(can), 20);
  EXPECT_LT(tiltDeg(can), 41);
  const Eigen::AlignedBox3f b = bounds(objectMesh(can, catalog()));
  EXPECT_LT(b.max().z(), Bin{}.wall_height);
  const Bin bin;
  const double to_wall = std::min({0.5 * bin.inner_size.x() - b.max().x(), b.min().x() + 0.5 * bin.inner_size.x(),
                                   0.5 * bin.inner_size.y() - b.max().y(), b.min().y() + 0.5 * bin.inner_size.y()});
  EXPECT_LT(to_wall, 0.005);  // its top at a wall
  EXPECT_TRUE(insideBin(objectMesh(lean.objects.front(), catalog()), bin));
}

TEST(Arrangements, AMixedPileIsTheSameForTheSameSeedAndInterpenetratesBy2mmAtMost) {
  const std::vector<std::string> classes = drawClasses(catalog().classNames(), 12, 21);
  const Arrangements shares{0.2, 0.2, 0.2, 0.1};
  ArrangedPile a, b;
  const DropReport r1 = settled(classes, shares, 21, &a), r2 = settled(classes, shares, 21, &b);
  EXPECT_GT(a.placed.size(), 3u);
  ASSERT_EQ(r1.objects.size(), r2.objects.size());
  for (std::size_t k = 0; k < r1.objects.size(); ++k) EXPECT_TRUE(r1.objects[k].pose.isApprox(r2.objects[k].pose, 0));
  EXPECT_EQ(r1.objects.size() + r1.lost.size(), 12u);
  EXPECT_LE(r1.max_penetration, 0.002);
  const Bin bin;
  for (const SceneObject& o : r1.objects) EXPECT_TRUE(insideBin(objectMesh(o, catalog()), bin)) << o.class_name;
}
