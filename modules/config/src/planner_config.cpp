#include "pilepick/config/planner_config.h"

#include <algorithm>

#include "pilepick/config/yaml_field.h"

namespace pilepick {
namespace {

void checkPlanner(const yaml::Field& f, const std::string& name, const std::vector<std::string>& known) {
  if (known.empty() || std::find(known.begin(), known.end(), name) != known.end()) return;
  std::string list;
  for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
  f.fail("unknown planner '" + name + "' (known: " + list + ")");
}

}  // namespace

PlannerSettings loadPlannerConfig(const std::string& path, const std::vector<std::string>& known_planners) {
  const yaml::Field root = yaml::Field::load(path);
  root.requireMapWith({"planner", "time_limit", "padding", "contact_padding", "check_resolution", "seed",
                       "lift_height", "speeds", "simplify", "straight_first", "grasp_candidates", "home", "drop_off",
                       "benchmark_planners"});
  PlannerSettings s;
  s.planner = root.getString("planner", s.planner);
  if (root.has("planner")) checkPlanner(root["planner"], s.planner, known_planners);
  s.time_limit = yaml::boundedDouble(root, "time_limit", s.time_limit, 1e-3, 3600);
  s.padding = yaml::boundedDouble(root, "padding", s.padding, 0, 0.1);
  s.contact_padding = yaml::boundedDouble(root, "contact_padding", s.contact_padding, 0, 0.05);
  s.check_resolution = yaml::boundedDouble(root, "check_resolution", s.check_resolution, 1e-4, 0.1);
  s.seed = static_cast<std::uint32_t>(yaml::boundedInt(root, "seed", s.seed, 0, 4294967295L));
  s.lift_height = yaml::boundedDouble(root, "lift_height", s.lift_height, -10, 10);
  if (root.has("speeds")) {
    const yaml::Field v = root["speeds"];
    v.requireMapWith({"linear", "angular", "contact"});
    s.linear_speed = yaml::boundedDouble(v, "linear", s.linear_speed, 1e-3, 10);
    s.angular_speed = yaml::boundedDouble(v, "angular", s.angular_speed, 1e-3, 100);
    s.contact_speed = yaml::boundedDouble(v, "contact", s.contact_speed, 1e-3, 10);
  }
  s.simplify = root.getBool("simplify", s.simplify);
  s.straight_first = root.getBool("straight_first", s.straight_first);
  s.grasp_candidates = static_cast<int>(yaml::boundedInt(root, "grasp_candidates", s.grasp_candidates, 1, 1000));
  if (root.has("home")) s.home = yaml::readPose(root["home"], false);
  if (root.has("drop_off")) s.drop_off = yaml::readPose(root["drop_off"], false);
  if (root.has("benchmark_planners")) {
    const yaml::Field list = root["benchmark_planners"];
    list.requireSequence();
    for (std::size_t i = 0; i < list.size(); ++i) checkPlanner(list[i], list[i].asString(), known_planners);
  }
  return s;
}

std::vector<std::string> benchmarkPlanners(const std::string& path) {
  const yaml::Field root = yaml::Field::load(path);
  std::vector<std::string> out;
  if (root.has("benchmark_planners")) {
    const yaml::Field list = root["benchmark_planners"];
    list.requireSequence();
    for (std::size_t i = 0; i < list.size(); ++i) out.push_back(list[i].asString());
  }
  if (out.empty()) out.push_back(root.getString("planner", PlannerSettings{}.planner));
  return out;
}

}  // namespace pilepick
