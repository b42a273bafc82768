#include "pilepick/pipeline/plan_file.h"

#include "json_reader.h"

namespace pilepick {
namespace {

using json_reader::json;
using json_reader::Reader;

const json& arrayAt(const Reader& r, const json& j, const std::string& key, const std::string& where) {
  const json& v = r.at(j, key, where);
  if (!v.is_array()) throw InputError(r.file, where + key, "must be a list");
  return v;
}

bool flag(const Reader& r, const json& j, const std::string& key, const std::string& where) {
  const json& v = r.at(j, key, where);
  if (!v.is_boolean()) throw InputError(r.file, where + key, "must be true or false");
  return v.get<bool>();
}

std::string text(const Reader& r, const json& j, const std::string& key, const std::string& where) {
  const json& v = r.at(j, key, where);
  if (!v.is_string()) throw InputError(r.file, where + key, "must be a string");
  return v.get<std::string>();
}

Eigen::Quaterniond quaternion(const Reader& r, const json& j, const std::string& key, const std::string& where) {
  const json& q = r.at(j, key, where);
  if (!q.is_array() || q.size() != 4) throw InputError(r.file, where + key, "must be [w, x, y, z]");
  double c[4];
  for (int k = 0; k < 4; ++k) {
    if (!q[k].is_number() || !std::isfinite(q[k].get<double>()))
      throw InputError(r.file, where + key, "must hold four finite numbers");
    c[k] = q[k].get<double>();
  }
  const Eigen::Quaterniond out(c[0], c[1], c[2], c[3]);
  if (!(out.norm() > 1e-6)) throw InputError(r.file, where + key, "must not be zero");
  return out.normalized();
}

Eigen::Vector3d finiteVec(const Reader& r, const json& j, const std::string& key, const std::string& where) {
  const Eigen::Vector3d v = r.vec3(j, key, where);
  if (!v.allFinite()) throw InputError(r.file, where + key, "must hold finite numbers");
  return v;
}

WaypointKind kindOf(const Reader& r, const std::string& name, const std::string& field) {
  for (WaypointKind k : {WaypointKind::Start, WaypointKind::Free, WaypointKind::Approach, WaypointKind::Lift,
                         WaypointKind::Transfer, WaypointKind::Sweep})
    if (name == toString(k)) return k;
  throw InputError(r.file, field, "\"" + name + "\" is not a waypoint kind (start, free, approach, lift, transfer, sweep)");
}

ActionKind actionOf(const Reader& r, const std::string& name) {
  for (ActionKind k : {ActionKind::None, ActionKind::Grasp, ActionKind::Sweep})
    if (name == toString(k)) return k;
  throw InputError(r.file, "action", "\"" + name + "\" is not an action (none, grasp, sweep)");
}

}  // namespace

PlanFile readPlanFile(const std::string& file) {
  const json j = json_reader::readJson(file);
  const Reader r{file};
  if (!j.is_object()) throw InputError(file, "", "must be a JSON object");
  PlanFile out;
  Path& p = out.path;
  p.found = flag(r, j, "found", "");
  p.action = actionOf(r, text(r, j, "action", ""));
  p.segment = static_cast<int>(r.number(j, "segment", ""));
  if (j.contains("tool")) {
    const std::string tool = text(r, j, "tool", "");
    if (tool != toString(Tool::Jaws) && tool != toString(Tool::Suction))
      throw InputError(file, "tool", "\"" + tool + "\" is not a tool (jaws, suction)");
    p.tool = tool == toString(Tool::Suction) ? Tool::Suction : Tool::Jaws;
  }
  if (j.contains("drag")) p.drag = flag(r, j, "drag", "");
  if (j.contains("class") && j["class"].is_string()) out.class_name = j["class"].get<std::string>();
  if (j.contains("reason") && j["reason"].is_string()) p.reason = j["reason"].get<std::string>();
  const json& waypoints = arrayAt(r, j, "waypoints", "");
  constexpr std::size_t kMaxWaypoints = 100000;
  if (waypoints.size() > kMaxWaypoints)
    throw InputError(file, "waypoints", "holds " + std::to_string(waypoints.size()) + ", more than " +
                                            std::to_string(kMaxWaypoints));
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const json& w = waypoints[i];
    const std::string where = "waypoints[" + std::to_string(i) + "].";
    Waypoint out_w;
    out_w.kind = kindOf(r, text(r, w, "kind", where), where + "kind");
    out_w.time = r.number(w, "time", where);
    const json& pose = r.at(w, "pose", where);
    out_w.pose.translation() = finiteVec(r, pose, "position", where + "pose.");
    out_w.pose.linear() = quaternion(r, pose, "quaternion", where + "pose.").toRotationMatrix();
    out_w.opening = r.number(w, "opening", where);
    out_w.holding = flag(r, w, "holding", where);
    p.waypoints.push_back(out_w);
  }
  if (j.contains("held_box")) {
    const json& b = j["held_box"];
    p.held_box.center = finiteVec(r, b, "center", "held_box.");
    p.held_box.size = finiteVec(r, b, "size", "held_box.");
    p.held_box.rotation = quaternion(r, b, "quaternion", "held_box.");
  }
  if (j.contains("gripper")) {
    const json& g = j["gripper"];
    GripperModel& m = out.gripper;
    for (auto [key, value] : {std::pair{"max_opening", &m.max_opening}, {"finger_width", &m.finger_width},
                              {"finger_thickness", &m.finger_thickness}, {"finger_length", &m.finger_length},
                              {"palm_width", &m.palm_width}, {"palm_depth", &m.palm_depth},
                              {"palm_height", &m.palm_height}, {"approach_clearance", &m.approach_clearance}}) {
      *value = r.number(g, key, "gripper.");
      if (*value < 0 || *value > 10) throw InputError(file, std::string("gripper.") + key, "must be 0..10 m");
    }
    for (auto [key, value] : {std::pair{"suction_diameter", &m.suction.diameter}, {"suction_reach", &m.suction.reach}})
      if (g.contains(key)) {
        *value = r.number(g, key, "gripper.");
        if (*value < 0 || *value > 1) throw InputError(file, std::string("gripper.") + key, "must be 0..1 m");
      }
  }
  if (j.contains("occupancy_resolution")) out.resolution = r.number(j, "occupancy_resolution", "");
  if (j.contains("occupancy_occupied_voxels")) {
    const json& v = j["occupancy_occupied_voxels"];
    if (!v.is_number_unsigned()) throw InputError(file, "occupancy_occupied_voxels", "must be a voxel count");
    out.occupied_voxels = v.get<std::size_t>();
  }
  return out;
}

}  // namespace pilepick
