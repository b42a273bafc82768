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
  root.requireMapWith({"max_opening", "finger", "palm", "approach_clearance", "max_push_force"});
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
  return g;
}

}  // namespace pilepick
