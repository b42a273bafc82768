#include <gtest/gtest.h>

#include "pilepick/physics/pile_simulator.h"
#include "pilepick/scene/catalog.h"
#include "catalog_objects.h"

using namespace pilepick;

namespace {

const Catalog& catalog() { return pilepick::testing::projectCatalog(); }

std::vector<std::string> allClasses() {
  std::vector<std::string> names;
  for (const auto& c : catalog().classes()) names.push_back(c.name);
  return names;
}

SceneObject at(const std::string& name, const Eigen::Vector3d& p,
               const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  return pilepick::testing::objectAt(name, p, q);
}

}  // namespace

TEST(PileSimulator, SettledPileIsInsideTheBinWithoutInterpenetration) {
  const Bin bin;
  for (std::uint64_t seed : {3u, 11u}) {
    SCOPED_TRACE(seed);
    const DropReport r = dropPile(bin, catalog(), drawClasses(allClasses(), 12, seed), seed);
    EXPECT_TRUE(r.settle.at_rest);
    EXPECT_EQ(r.objects.size() + r.lost.size(), 12u);
    EXPECT_GE(r.objects.size(), 11u);
    EXPECT_LE(r.max_penetration, 0.002);
    for (const SceneObject& o : r.objects) EXPECT_TRUE(insideBin(objectMesh(o, catalog()), bin)) << o.class_name;
  }
}

TEST(PileSimulator, SameSeedSamePoses) {
  const Bin bin;
  const auto classes = drawClasses(allClasses(), 8, 5);
  const DropReport a = dropPile(bin, catalog(), classes, 5), b = dropPile(bin, catalog(), classes, 5);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i)
    EXPECT_EQ(a.objects[i].pose.matrix(), b.objects[i].pose.matrix()) << i;
  const DropReport c = dropPile(bin, catalog(), classes, 6);
  EXPECT_NE(a.objects[0].pose.matrix(), c.objects[0].pose.matrix());
}

TEST(PileSimulator, CanRestsInsideABowl) {
  // A bowl collides as its pieces, not as its hull: a can dropped into it sinks below
  // the rim (0.055 m) instead of lying across the top.
  PileSimulator sim(Bin{}, catalog());
  sim.add(at("bowl", {0, 0, 0.0276}));
  sim.add(at("tuna_can", {0, 0, 0.09}));
  EXPECT_TRUE(sim.settle().at_rest);
  const auto objects = sim.objects();
  EXPECT_LT(objects[1].pose.translation().z(), 0.04);
  EXPECT_NEAR(objects[0].pose.translation().z(), 0.0275, 0.003);  // the bowl stays put
}

TEST(PileSimulator, PickLetsWhatLayOnTopFall) {
  PileSimulator sim(Bin{}, catalog());
  sim.add(at("cereal_box", {0, 0, 0.026}, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))));
  sim.add(at("mint_box", {0, 0, 0.0625}));
  sim.settle();
  const double on_top = sim.objects()[1].pose.translation().z();
  EXPECT_NEAR(on_top, 0.0505 + 0.0105, 0.004);
  sim.remove(0);
  EXPECT_TRUE(sim.settle().at_rest);
  ASSERT_EQ(sim.size(), 1u);
  EXPECT_NEAR(sim.objects()[0].pose.translation().z(), 0.0105, 0.003);
}

TEST(PileSimulator, SweepPushesObjectsAlongTheLine) {
  PileSimulator sim(Bin{}, catalog());
  sim.add(at("sponge", {-0.05, 0, 0.02}));
  sim.settle();
  sim.sweep({-0.18, 0, 0.03}, {0.05, 0, 0.03}, {0.01, 0.2, 0.04});
  const double x = sim.objects()[0].pose.translation().x();
  EXPECT_GT(x, 0.05);  // pushed ahead of the paddle's end
  EXPECT_LT(x, 0.2);
}
