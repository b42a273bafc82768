#include "pilepick/pipeline/decide_job.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "pilepick/config/gripper_config.h"
#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"
#include "pilepick/decision/grasp_estimator.h"
#include "pilepick/pipeline/blocking_model_file.h"
#include "pilepick/pipeline/perception_reader.h"
#include "pilepick/viz/decision_overlay.h"
#include "pilepick/viz/png.h"
#include "json_numbers.h"

namespace pilepick {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using json_numbers::number;
using json_numbers::vec;
constexpr auto poseJson = json_numbers::positionQuaternion;

std::string name(const Segments& segments, int i) {
  return i >= 0 && i < static_cast<int>(segments.size()) ? std::to_string(i) + " " + segments[i].class_name : "none";
}

// The two cameras see the same image from the same place (to a millimetre and a pixel).
void checkSameCamera(const CameraModel& a, const CameraModel& b, const std::string& file) {
  const bool same = a.width == b.width && a.height == b.height && std::abs(a.fx - b.fx) < 0.5 &&
                    std::abs(a.fy - b.fy) < 0.5 && std::abs(a.cx - b.cx) < 0.5 && std::abs(a.cy - b.cy) < 0.5 &&
                    (a.pose.translation() - b.pose.translation()).norm() < 1e-3 &&
                    Eigen::AngleAxisd(a.pose.linear().transpose() * b.pose.linear()).angle() < 1e-3;
  if (!same)
    throw InputError(file, "camera", "the perception was made by another camera than the scene's (" +
                                         std::to_string(a.width) + "x" + std::to_string(a.height) + " fx " +
                                         std::to_string(a.fx) + " vs " + std::to_string(b.width) + "x" +
                                         std::to_string(b.height) + " fx " + std::to_string(b.fx) + ", or another pose)");
}

}  // namespace

BinGeometry binGeometry(const Bin& bin) {
  BinGeometry g;
  g.inner_size = bin.inner_size;
  g.wall_height = bin.wall_height;
  g.wall_thickness = bin.wall_thickness;
  g.pose = bin.pose;
  return g;
}

DecisionParams decisionParams(const Catalog& catalog, const BlockingModel* judge) {
  DecisionParams params;
  params.blocking.model = judge;
  if (judge && judge->usefulExponent()) params.blocking.useful_exponent = *judge->usefulExponent();
  params.blocking.class_size = catalog.sizes();
  return params;
}

ShapeFitter shapeFitterOf(const Catalog& catalog) {
  std::map<int, TriangleMesh> meshes;
  for (const ObjectClass& c : catalog.classes()) meshes.emplace(c.id, c.mesh);
  return ShapeFitter(meshes);
}

TargetSpec targetOf(const Catalog& catalog, const std::string& class_name) {
  const ObjectClass* c = catalog.find(class_name);
  if (!c) throw InputError("--target", "", "unknown class '" + class_name + "' (known: " + catalog.names() + ")");
  TargetSpec t;
  t.class_id = c->id;
  t.class_name = c->name;
  t.dimensions = bounds(c->mesh).sizes().cast<double>();
  return t;
}

std::string headline(const Decision& d, const Segments& segments) {
  const Action& a = d.action;
  if (a.kind == ActionKind::Grasp) {
    const int s = a.grasp.segment;
    std::string line = "next: grasp " + name(segments, s) +
                       (a.grasp.tool == Tool::Suction ? std::string(" by suction")
                                                      : ", jaws " + std::to_string(std::lround(a.grasp.opening * 1000)) + " mm");
    if (s != d.target) line += " (it blocks the " + d.target_class_name + ")";
    return line;
  }
  if (a.kind == ActionKind::Sweep && !d.instances.empty()) {
    const int pushed = d.next_object >= 0 ? d.next_object : d.target;
    return (a.sweep.drag ? "next: drag " + name(segments, pushed) + " off the wall" : "next: push " + name(segments, pushed)) +
           " (no grasp where it lies)";
  }
  if (a.kind == ActionKind::Sweep) return "next: sweep (no " + d.target_class_name + " in sight)";
  if (d.next_object >= 0) return "take " + name(segments, d.next_object) + " next, but no grasp: " + a.reason;
  return "no action: " + a.reason;
}

std::string encodeDecisionJson(const Decision& d, const Segments& segments) {
  json instances = json::array(), blocking = json::array(), places = json::array(), candidates = json::array();
  for (const auto& t : d.instances)
    instances.push_back({{"segment", t.segment}, {"score", number(t.score)}, {"hidden_fraction", number(t.hidden_fraction)}, {"rank", number(t.rank)}});
  for (const auto& e : d.blocking)
    blocking.push_back({{"blocker", e.blocker}, {"blocked", e.blocked}, {"reason", toString(e.reason)},
                        {"overlap_px", e.overlap_px}, {"blocker_front_px", e.blocker_front_px},
                        {"depth_gap", number(e.depth_gap)}, {"ambiguous", e.ambiguous},
                        {"corridor_points", e.corridor_points}, {"corridor_overlap", number(e.corridor_overlap)},
                        {"height_above", number(e.height_above)}, {"cycle_broken", e.cycle_broken}, {"evidence", e.evidence}});
  for (const auto& h : d.hiding_places)
    places.push_back({{"segment", h.segment}, {"probability", number(h.probability)}, {"volume", number(h.volume)},
                      {"center", vec(h.center)}, {"evidence", h.evidence}});
  const Action& a = d.action;
  json action = {{"kind", toString(a.kind)}, {"reason", a.reason}};
  if (a.kind == ActionKind::Grasp) {
    for (const auto& c : a.grasp.candidates)
      candidates.push_back({{"tool", toString(c.tool)}, {"pose", poseJson(c.pose)}, {"opening", number(c.opening)}, {"width", number(c.width)},
                            {"depth", number(c.depth)}, {"angle", number(c.angle)},
                            {"tilt", number(leanFromDown(c))}, {"score", number(c.score)},
                            {"feasible", c.feasible}, {"rejection", c.rejection},
                            {"on_fitted_shapes", c.on_fitted_shapes}});
    action["grasp"] = {{"segment", a.grasp.segment}, {"class", segments.at(a.grasp.segment).class_name},
                       {"tool", toString(a.grasp.tool)}, {"pose", poseJson(a.grasp.pose)}, {"opening", number(a.grasp.opening)}, {"candidates", candidates}};
  } else if (a.kind == ActionKind::Sweep) {
    action["sweep"] = {{"start", vec(a.sweep.start)}, {"end", vec(a.sweep.end)}, {"height", number(a.sweep.height)},
                       {"direction", vec(a.sweep.direction)}, {"drag", a.sweep.drag}};
  }
  json order = json::array(), picks = json::array();
  for (const int s : d.order) order.push_back({{"segment", s}, {"class", segments.at(s).class_name}});
  for (const PickOdds& c : d.likely_picks)
    picks.push_back({{"segment", c.segment}, {"class", segments.at(c.segment).class_name}, {"free", number(c.free)},
                     {"useful", number(c.useful)}, {"p_right", number(c.right)}});
  const json out = {{"target", {{"class", d.target_class_name}, {"class_id", d.target_class_id}, {"segment", d.target}}},
                    {"next_action", action},
                    {"next_object", d.next_object},
                    {"picking_order", order},
                    {"blockers", d.blockers},
                    {"target_instances", instances},
                    {"blocking", blocking},
                    {"hiding_places", places},
                    {"likely_picks", picks},
                    {"evidence", d.evidence},
                    {"summary", headline(d, segments)}};
  return out.dump(1) + "\n";
}

DecidedView perceiveView(const DecideJob& job, const Catalog& catalog) {
  const TargetSpec target = targetOf(catalog, job.target);
  DecidedView v;
  v.gripper = loadGripperConfig(job.gripper);
  if (!job.perception.empty()) {
    PerceptionFolder folder = readPerceptionFolder(job.perception);
    if (!job.perceive.scene.empty()) {
      const Scene scene = loadScene(job.perceive.scene, catalog);
      checkSameCamera(scene.camera, folder.camera, (fs::path(job.perception) / "segments.json").string());
      if (!folder.bin) folder.bin = scene.bin;
    }
    v.segmenter = folder.segmenter;
    if (folder.target == target.class_name) v.second_look = folder.second_look;
    v.camera = folder.camera;
    v.bin = folder.bin;
    v.segments = std::move(folder.segments);
    v.graph = std::move(folder.graph);
    v.rgb = std::move(folder.rgb);
    v.depth = std::move(folder.depth);
    v.occupancy = std::move(folder.occupancy);
  } else {
    PerceiveJob looking = job.perceive;
    looking.wanted_class = target.class_id;
    Perception p = perceive(looking, catalog);
    v.second_look = p.second_look;
    v.occupancy = occupancyOf(p, job.perceive.resolution);
    v.segmenter = p.segmenter;
    v.camera = p.camera;
    v.bin = p.bin;
    v.segments = std::move(p.fusion.segments);
    v.graph = std::move(p.fusion.graph);
    v.rgb = std::move(p.rgb);
    v.depth = std::move(p.fusion.depth);
  }
  const std::string source = job.perception.empty() ? job.perceive.scene + job.perceive.recorded.cloud : job.perception;
  if (v.segments.empty()) throw InputError(source, "segments", "empty: nothing was perceived to decide on");
  // The judge weighs the fitted shapes; planning carries a grasped object as its fitted shape.
  const BinGeometry bin_geometry = v.bin ? binGeometry(*v.bin) : BinGeometry{};
  v.fits = shapeFitterOf(catalog).fitAll(v.segments, {&v.camera, v.depth.empty() ? nullptr : &v.depth},
                                         v.bin ? &bin_geometry : nullptr);
  if (v.rgb.empty()) v.rgb = Image<std::uint8_t>(v.camera.width, v.camera.height, 3, 60);
  return v;
}

namespace {

// The judge `job` names on the command line, read before perception's seconds are spent.
std::optional<BlockingModel> namedJudge(const DecideJob& job) {
  if (job.blocking_model.empty() || job.blocking_model == "none") return std::nullopt;
  return loadBlockingModel(job.blocking_model);
}

void decideWith(DecidedView& v, const DecideJob& job, const Catalog& catalog, std::optional<BlockingModel> judge) {
  const TargetSpec target = targetOf(catalog, job.target);
  if (job.blocking_model.empty()) {
    const auto known = job.blocking_models.find(v.segmenter);
    if (known != job.blocking_models.end() && known->second != "none") judge.emplace(loadBlockingModel(known->second));
  }
  const BinGeometry bin_geometry = v.bin ? binGeometry(*v.bin) : BinGeometry{};
  DecisionParams params = decisionParams(catalog, judge ? &*judge : nullptr);
  if (judge) params.blocking.shape_fits = &v.fits;
  const DecisionMaker maker(v.gripper, bin_geometry, params);
  const std::string source = job.perception.empty() ? job.perceive.scene + job.perceive.recorded.cloud : job.perception;
  try {
    v.decision = maker.decide(target, v.segments, v.graph, v.occupancy ? &*v.occupancy : nullptr);
  } catch (const std::invalid_argument& e) {
    throw InputError(source, "", e.what());
  }
  if (!v.second_look.empty()) v.decision.evidence.insert(v.decision.evidence.begin(), v.second_look);
}

}  // namespace

void decideIn(DecidedView& v, const DecideJob& job, const Catalog& catalog) { decideWith(v, job, catalog, namedJudge(job)); }

DecidedView decideView(const DecideJob& job) {
  const Catalog catalog = Catalog::load(job.perceive.catalog);
  std::optional<BlockingModel> judge = namedJudge(job);
  DecidedView v = perceiveView(job, catalog);
  decideWith(v, job, catalog, std::move(judge));
  return v;
}

Image<std::uint8_t> decisionPicture(const DecidedView& v) {
  std::vector<OverlayInstance> overlay;
  for (std::size_t i = 0; i < v.segments.size(); ++i)
    overlay.push_back({v.segments[i].full, v.segments[i].visible, std::to_string(i) + " " + v.segments[i].class_name});
  return drawDecision(v.rgb, overlay, v.camera, v.gripper, v.decision, headline(v.decision, v.segments));
}

void writeDecision(const DecidedView& v, const std::string& out_dir) {
  const fs::path out = out_dir;
  writeFileAtomically(out / "decision.png", encodePng(decisionPicture(v)));
  writeFileAtomically(out / "decision.json", encodeDecisionJson(v.decision, v.segments));
}

Decision runDecideJob(const DecideJob& job) {
  const DecidedView v = decideView(job);
  writeDecision(v, job.out);
  return v.decision;
}

}  // namespace pilepick
