#include "pilepick/config/gripper_config.h"

#include "pilepick/config/yaml_field.h"

namespace pilepick {
namespace {

// A length in metres: above `lo` (or at it, when `zero_ok`) and at most a metre, which
// catches millimetres written where metres belong.
double length(const yaml::Field& f, const std::string& key, double fallback, bool zero_ok = false) {
  const double v = f.getDouble(key, fallback);
  if (v < 0 || (v == 0 && !zero_ok) || v > 1)
    f[key].fail(std::string("must be ") + (zero_ok ? ">= 0" : "> 0") + " and <= 1 (metres), got " +
                f[key].node().Scalar());
  return v;
}

}  // namespace

GripperModel loadGripperConfig(const std::string& path) {
  const yaml::Field root = yaml::Field::load(path);
  root.requireMapWith({"max_opening", "finger", "palm", "approach_clearance", "max_push_force", "drag_force",
                       "jaws_max_tilt_deg", "suction"});
  GripperModel g;
  g.max_opening = length(root, "max_opening", g.max_opening);
  if (root.has("finger")) {
    const yaml::Field f = root["finger"];
    f.requireMapWith({"width", "thickness", "length"});
    g.finger_width = length(f, "width", g.finger_width);
    g.finger_thickness = length(f, "thickness", g.finger_thickness);
    g.finger_length = length(f, "length", g.finger_length);
  }
  if (root.has("palm")) {
    const yaml::Field p = root["palm"];
    p.requireMapWith({"width", "depth", "height"});
    g.palm_width = length(p, "width", g.palm_width);
    g.palm_depth = length(p, "depth", g.palm_depth);
    g.palm_height = length(p, "height", g.palm_height);
  }
  g.approach_clearance = length(root, "approach_clearance", g.approach_clearance, true);
  g.max_push_force = root.getDouble("max_push_force", g.max_push_force);
  if (!(g.max_push_force > 0) || g.max_push_force > 1000)
    root["max_push_force"].fail("must be > 0 and <= 1000 (newtons), got " + root["max_push_force"].node().Scalar());
  g.drag_force = root.getDouble("drag_force", g.drag_force);
  if (!(g.drag_force > 0) || g.drag_force > g.max_push_force)
    root["drag_force"].fail("must be > 0 and <= max_push_force (newtons), got " + root["drag_force"].node().Scalar());
  const double lean = root.getDouble("jaws_max_tilt_deg", g.jaws_max_tilt * 180 / 3.14159265358979323846);
  if (!(lean >= 0 && lean <= 60))
    root["jaws_max_tilt_deg"].fail("must be 0..60 (degrees from straight down), got " + root["jaws_max_tilt_deg"].node().Scalar());
  g.jaws_max_tilt = lean * 3.14159265358979323846 / 180;
  if (root.has("suction")) {
    const yaml::Field c = root["suction"];
    c.requireMapWith({"diameter", "reach", "flatness", "max_tilt_deg", "lip_sectors"});
    SuctionCup& cup = g.suction;
    cup.diameter = length(c, "diameter", 0.0, true);
    cup.reach = length(c, "reach", cup.reach);
    cup.flatness = length(c, "flatness", cup.flatness);
    const double tilt = c.getDouble("max_tilt_deg", cup.max_tilt * 180 / 3.14159265358979323846);
    if (!(tilt >= 0 && tilt <= 90)) c["max_tilt_deg"].fail("must be 0..90 (degrees from straight down), got " + c["max_tilt_deg"].node().Scalar());
    cup.max_tilt = tilt * 3.14159265358979323846 / 180;
    const long sectors = c.getInt("lip_sectors", cup.lip_sectors);
    if (sectors < 3 || sectors > 64) c["lip_sectors"].fail("must be 3..64, got " + c["lip_sectors"].node().Scalar());
    cup.lip_sectors = static_cast<int>(sectors);
  }
  return g;
}

}  // namespace pilepick
