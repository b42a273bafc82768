// configs/gripper.yaml and its loader: the reference values, and bad values refused
// with one line naming the field.
#include <gtest/gtest.h>

#include <cmath>

#include "load_error.h"
#include "pilepick/config/gripper_config.h"
#include "pilepick/core/error.h"

using namespace pilepick;
using pilepick::testing::sourcePath;
using pilepick::testing::TempDir;

namespace {

std::string errorOf(const std::string& text) { return pilepick::testing::loadError("g.yaml", text, loadGripperConfig); }

}  // namespace

TEST(GripperConfig, ShippedFileHoldsTheReferenceGripper) {
  const GripperModel g = loadGripperConfig(sourcePath("configs/gripper.yaml"));
  EXPECT_DOUBLE_EQ(g.max_opening, 0.080);
  EXPECT_DOUBLE_EQ(g.finger_width, 0.020);
  EXPECT_DOUBLE_EQ(g.finger_thickness, 0.010);
  EXPECT_DOUBLE_EQ(g.finger_length, 0.050);
  EXPECT_DOUBLE_EQ(g.palm_width, 0.080);
  EXPECT_DOUBLE_EQ(g.palm_depth, 0.030);
  EXPECT_DOUBLE_EQ(g.palm_height, 0.030);
  EXPECT_DOUBLE_EQ(g.approach_clearance, 0.050);
  EXPECT_DOUBLE_EQ(g.max_push_force, 60.0);
  EXPECT_DOUBLE_EQ(g.drag_force, 15.0);
  EXPECT_NEAR(g.jaws_max_tilt, 40 * M_PI / 180, 1e-12);
  EXPECT_TRUE(g.suction.present());
  EXPECT_DOUBLE_EQ(g.suction.diameter, 0.030);
  EXPECT_DOUBLE_EQ(g.suction.reach, 0.020);
  EXPECT_DOUBLE_EQ(g.suction.flatness, 0.0015);
  EXPECT_NEAR(g.suction.max_tilt, 60 * M_PI / 180, 1e-12);
  EXPECT_EQ(g.suction.lip_sectors, 12);
}

TEST(GripperConfig, AHandWithoutASuctionBlockHasNoCup) {
  TempDir dir;
  EXPECT_FALSE(loadGripperConfig(dir.write("g.yaml", "max_opening: 0.08\n")).suction.present());
  EXPECT_FALSE(loadGripperConfig(dir.write("h.yaml", "suction: {diameter: 0}\n")).suction.present());
  const GripperModel g = loadGripperConfig(dir.write("c.yaml", "suction: {diameter: 0.04, max_tilt_deg: 30}\n"));
  EXPECT_DOUBLE_EQ(g.suction.diameter, 0.04);
  EXPECT_NEAR(g.suction.max_tilt, M_PI / 6, 1e-12);
}

TEST(GripperConfig, ValuesAreRead) {
  TempDir dir;
  const GripperModel g =
      loadGripperConfig(dir.write("g.yaml", "max_opening: 0.1\nfinger: {length: 0.06}\napproach_clearance: 0\njaws_max_tilt_deg: 0\n"));
  EXPECT_DOUBLE_EQ(g.max_opening, 0.1);
  EXPECT_DOUBLE_EQ(g.jaws_max_tilt, 0.0);
  EXPECT_DOUBLE_EQ(g.finger_length, 0.06);
  EXPECT_DOUBLE_EQ(g.finger_width, 0.020);  // kept
  EXPECT_DOUBLE_EQ(g.approach_clearance, 0.0);
}

TEST(GripperConfig, BadValuesAreInputErrors) {
  EXPECT_EQ(errorOf("max_opening: -0.08\n"), "g.yaml: max_opening: must be > 0 and <= 1 (metres), got -0.08");
  EXPECT_EQ(errorOf("max_opening: 0\n"), "g.yaml: max_opening: must be > 0 and <= 1 (metres), got 0");
  EXPECT_EQ(errorOf("max_opening: 80\n"), "g.yaml: max_opening: must be > 0 and <= 1 (metres), got 80");
  EXPECT_EQ(errorOf("palm: {height: -1}\n"), "g.yaml: palm.height: must be > 0 and <= 1 (metres), got -1");
  EXPECT_EQ(errorOf("approach_clearance: -0.01\n"),
            "g.yaml: approach_clearance: must be >= 0 and <= 1 (metres), got -0.01");
  EXPECT_EQ(errorOf("drag_force: 0\n"), "g.yaml: drag_force: must be > 0 and <= max_push_force (newtons), got 0");
  EXPECT_EQ(errorOf("max_push_force: 20\ndrag_force: 25\n"),
            "g.yaml: drag_force: must be > 0 and <= max_push_force (newtons), got 25");
  EXPECT_EQ(errorOf("max_opening: wide\n"), "g.yaml: max_opening: expected a number, got 'wide'");
  EXPECT_EQ(errorOf("max_opening: .nan\n"), "g.yaml: max_opening: not a finite number");
  EXPECT_EQ(errorOf("suction: {diameter: 30}\n"), "g.yaml: suction.diameter: must be >= 0 and <= 1 (metres), got 30");
  EXPECT_EQ(errorOf("suction: {max_tilt_deg: 120}\n"),
            "g.yaml: suction.max_tilt_deg: must be 0..90 (degrees from straight down), got 120");
  EXPECT_EQ(errorOf("jaws_max_tilt_deg: 75\n"),
            "g.yaml: jaws_max_tilt_deg: must be 0..60 (degrees from straight down), got 75");
  EXPECT_EQ(errorOf("suction: {lip_sectors: 2}\n"), "g.yaml: suction.lip_sectors: must be 3..64, got 2");
  EXPECT_EQ(errorOf("suction: {flat: 0.001}\n"), "g.yaml: suction.flat: unknown key");
}

TEST(GripperConfig, UnknownKeysAreInputErrors) {
  EXPECT_EQ(errorOf("max_openning: 0.08\n"), "g.yaml: max_openning: unknown key");
  EXPECT_EQ(errorOf("finger: {lenght: 0.05}\n"), "g.yaml: finger.lenght: unknown key");
  EXPECT_EQ(errorOf("finger: 0.05\n"), "g.yaml: finger: expected a map");
}

TEST(GripperConfig, EmptyOrBrokenFileIsAnInputError) {
  EXPECT_EQ(errorOf(""), "g.yaml: empty document");
  EXPECT_EQ(errorOf("max_opening: [0.08\n").substr(0, 23), "g.yaml: line 2: not val");
  EXPECT_THROW(loadGripperConfig("/nonexistent/gripper.yaml"), InputError);
}
