#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "pilepick/core/error.h"
#include "pilepick/scene/catalog.h"
#include "temp_dir.h"

using namespace pilepick;
using pilepick::testing::sourcePath;
using pilepick::testing::TempDir;

TEST(Catalog, BuiltInHasThirteenClosedClassesWithStableIds) {
  const Catalog c = Catalog::load(sourcePath("configs/catalog.yaml"));
  ASSERT_EQ(c.classes().size(), 13u);
  std::set<int> ids;
  for (const ObjectClass& k : c.classes()) {
    SCOPED_TRACE(k.name);
    EXPECT_TRUE(ids.insert(k.id).second);
    EXPECT_TRUE(isClosed(k.mesh));
    EXPECT_GT(signedVolume(k.mesh), 0);
    const Eigen::Vector3f size = bounds(k.mesh).sizes();
    // Household items: every side between 1 cm and 30 cm.
    EXPECT_GT(size.minCoeff(), 0.01f);
    EXPECT_LT(size.maxCoeff(), 0.30f);
    // Centred on the bounding box.
    EXPECT_LT(bounds(k.mesh).center().norm(), 1e-5f);
  }
  EXPECT_EQ(c.find("chips_can")->id, 1);
  EXPECT_EQ(c.findId(13)->name, "spray_bottle");
  EXPECT_EQ(c.find("cann"), nullptr);
}

TEST(Catalog, SizesAreTheMeshBoundsOfEveryClass) {
  const Catalog c = Catalog::load(sourcePath("configs/catalog.yaml"));
  const auto sizes = c.sizes();
  ASSERT_EQ(sizes.size(), 13u);
  // The soda can: a cylinder of radius 0.033 m and height 0.122 m.
  Eigen::Vector3d can = sizes.at(c.find("soda_can")->id);
  std::sort(can.data(), can.data() + 3);
  EXPECT_NEAR(can.x(), 0.066, 1e-3);
  EXPECT_NEAR(can.y(), 0.066, 1e-3);
  EXPECT_NEAR(can.z(), 0.122, 1e-6);
}

TEST(Catalog, BowlMugAndCupAreReallyConcave) {
  const Catalog c = Catalog::load(sourcePath("configs/catalog.yaml"));
  for (const char* name : {"bowl", "mug", "cup"}) {
    SCOPED_TRACE(name);
    const ObjectClass& k = *c.find(name);
    EXPECT_TRUE(k.concave);
    // A vessel encloses far less than the solid of its outline: most of it is cavity.
    const Eigen::Vector3f s = bounds(k.mesh).sizes();
    const double outline = M_PI * s.y() * s.y() / 4 * s.z();
    EXPECT_LT(signedVolume(k.mesh), 0.4 * outline);
  }
  EXPECT_FALSE(c.find("soda_can")->concave);
}

TEST(Catalog, UserClassFromMeshFileIsScaledAndCentred) {
  TempDir dir;
  dir.write("part.obj", "v 0 0 0\nv 100 0 0\nv 0 100 0\nv 0 0 100\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::string path = dir.write("catalog.yaml",
                                     "classes:\n  - {name: part, id: 100, mesh: part.obj, mesh_scale: 0.001}\n");
  const Catalog c = Catalog::load(path);
  const ObjectClass& k = *c.find("part");
  EXPECT_EQ(k.shape, "mesh");
  EXPECT_NEAR(bounds(k.mesh).sizes().x(), 0.1, 1e-6);
  EXPECT_LT(bounds(k.mesh).center().norm(), 1e-6f);
}

namespace {
// The message of the InputError that loading `yaml` raises, with the file path replaced by "FILE".
std::string loadError(const std::string& yaml) {
  TempDir dir;
  const std::string path = dir.write("catalog.yaml", yaml);
  try {
    Catalog::load(path);
  } catch (const InputError& e) {
    std::string msg = e.what();
    const std::string folder = dir.path().string() + "/";
    if (msg.rfind(folder, 0) == 0) msg = msg.substr(folder.size());
    return msg;
  }
  return "no error";
}
}  // namespace

TEST(Catalog, BadEntriesNameTheField) {
  EXPECT_EQ(loadError("classes:\n  - {name: a, id: 1, shape: {type: cube, size: 1}}\n"),
            "catalog.yaml: classes[0].shape.type: unknown shape type 'cube' (expected box, cylinder, vessel, mug, "
            "bottle, spray_bottle)");
  EXPECT_EQ(loadError("classes:\n  - {name: a, id: 1, shape: {type: cylinder, radius: -1, height: 1}}\n"),
            "catalog.yaml: classes[0].shape.radius: must be positive");
  EXPECT_EQ(loadError("classes:\n  - {name: a, id: 1, shape: {type: box, size: [1, 1, 1]}}\n"
                      "  - {name: b, id: 1, shape: {type: box, size: [1, 1, 1]}}\n"),
            "catalog.yaml: classes[1].id: id must be unique and in 1..65535");
  EXPECT_EQ(loadError("classes:\n  - {name: a, id: 1, shape: {type: box, size: [1, 1, 1]}, color: [1, 0, 0]}\n"),
            "catalog.yaml: classes[0].color: unknown key");
  EXPECT_EQ(loadError("classes:\n  - {name: a, id: 1, mesh: nowhere.stl}\n"),
            "nowhere.stl: cannot open file (No such file or directory)");
  EXPECT_EQ(loadError("classes: [\n"), "catalog.yaml: line 2: not valid YAML (end of sequence flow not found)");
}
