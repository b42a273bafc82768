// Dataset presets (configs/datagen/*.yaml): the thesis's sizes, and bad values refused
// with one line naming the field.
#include <gtest/gtest.h>

#include "load_error.h"
#include "pilepick/config/dataset_config.h"
#include "pilepick/scene/catalog.h"

using namespace pilepick;
using pilepick::testing::sourcePath;

TEST(DatasetConfig, ThesisPresetsHaveTheThesisSizes) {
  const Catalog catalog = Catalog::load(sourcePath("configs/catalog.yaml"));
  struct Expect {
    const char* name;
    int images, objects;
  };
  for (const Expect& e : {Expect{"thesis-train", 1000, 9}, Expect{"thesis-val", 200, 9}, Expect{"thesis-test", 100, 12}}) {
    const DatasetConfig c = loadDatasetConfig(sourcePath(std::string("configs/datagen/") + e.name + ".yaml"), catalog.classNames());
    EXPECT_EQ(c.piles * c.views_per_pile, e.images) << e.name;
    EXPECT_EQ(c.objects, e.objects) << e.name;
    EXPECT_EQ(c.classes.size(), 13u);
    EXPECT_EQ(c.camera.width, 640);
    EXPECT_DOUBLE_EQ(c.min_visible_fraction, 0.0075);
  }
}

TEST(DatasetConfig, BadValuesNameTheField) {
  const Catalog catalog = Catalog::load(sourcePath("configs/catalog.yaml"));
  auto error = [&](const std::string& text) {
    return pilepick::testing::loadError("d.yaml", text, [&](const std::string& path) {
      return loadDatasetConfig(path, catalog.classNames());
    });
  };
  EXPECT_EQ(error("name: x\npiles: 0\n"), "d.yaml: piles: must be in 1..1000000");
  EXPECT_EQ(error("name: x\nclasses: [soda_can, cann]\n").substr(0, 40), "d.yaml: classes[1]: unknown class 'cann'");
  EXPECT_EQ(error("name: x\nobject: 3\n"), "d.yaml: object: unknown key");
  EXPECT_EQ(error("piles: 3\n"), "d.yaml: name: missing");
  EXPECT_EQ(error("name: x\nsplit: ../up\n"), "d.yaml: split: must be a plain folder name");
}
