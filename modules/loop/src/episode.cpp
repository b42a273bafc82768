#include "pilepick/loop/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <optional>

#include <nlohmann/json.hpp>

#include "pilepick/config/gripper_config.h"
#include "pilepick/config/planner_config.h"
#include "pilepick/core/error.h"
#include "pilepick/core/random.h"
#include "pilepick/decision/decision_maker.h"
#include "pilepick/decision/grasp_estimator.h"
#include "pilepick/decision/grasp_ways.h"
#include "pilepick/evaluate/true_shapes.h"
#include "pilepick/physics/pile_simulator.h"
#include "pilepick/pipeline/blocking_model_file.h"
#include "pilepick/pipeline/decide_job.h"
#include "pilepick/pipeline/perceive_job.h"
#include "pilepick/pipeline/perception_defaults.h"
#include "pilepick/pipeline/plan_job.h"
#include "pilepick/planning/motion_planner.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/segment/net_segmenter.h"
#include "pilepick/sensor/depth_camera.h"

namespace pilepick {
namespace {

using nlohmann::ordered_json;

enum class Policy { Pilepick, Thresholds, Random, Largest, Highest };

Policy policyOf(const std::string& name) {
  const std::vector<std::string>& names = policyNames();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::string all;
    for (const std::string& n : names) all += (all.empty() ? "" : ", ") + n;
    throw InputError("--policy", "", "\"" + name + "\" is not a policy (" + all + ")");
  }
  return static_cast<Policy>(it - names.begin());
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// An object counts as out of the bin when its centre is: outside the inner walls, or below
// the floor (on the table beside the bin).
bool outOfBin(const SceneObject& o, const Bin& bin) {
  const Eigen::Vector3d local = bin.pose.inverse() * o.pose.translation();
  return std::abs(local.x()) > 0.5 * bin.inner_size.x() || std::abs(local.y()) > 0.5 * bin.inner_size.y() ||
         local.z() < -0.005;
}

// The grasp a path carries out, as the true-shape check wants it: the pose the approach ends
// at and the opening the jaws come down with.
GraspCandidate executedGrasp(const Path& path) {
  GraspCandidate g;
  g.segment = path.segment;
  g.tool = path.tool;
  for (const Waypoint& w : path.waypoints)
    if (w.kind == WaypointKind::Approach) {
      g.pose = w.pose;
      g.opening = w.opening;
    }
  return g;
}

// The baselines: the target when a segment of its class is seen, else visible segments in
// the policy's order; the first with a feasible grasp is taken.
Action baselineAction(Policy policy, const Segments& segments, const std::string& target,
                      const GraspEstimator& grasps, const OccupancyMap& occupancy, const std::vector<int>& unplannable,
                      Rng& rng) {
  std::vector<int> order;
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (!segments[s].hidden()) order.push_back(static_cast<int>(s));
  if (policy == Policy::Random) {
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
  } else {
    const auto key = [&](int s) {
      return policy == Policy::Largest ? static_cast<double>(segments[s].points.size()) : segments[s].top.z();
    };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) > key(b); });
  }
  std::stable_partition(order.begin(), order.end(), [&](int s) { return segments[s].class_name == target; });
  Action a;
  a.reason = "no visible object has a feasible grasp";
  for (const int s : order) {
    if (std::find(unplannable.begin(), unplannable.end(), s) != unplannable.end()) continue;
    std::vector<GraspCandidate> candidates = grasps.estimate(segments[s], s, &occupancy);
    const GraspCandidate* best = bestGrasp(candidates);
    if (!best || !best->feasible) continue;
    a.kind = ActionKind::Grasp;
    a.grasp.segment = s;
    a.grasp.pose = best->pose;
    a.grasp.opening = best->opening;
    a.grasp.candidates = std::move(candidates);
    a.reason = segments[s].class_name == target ? "the target is seen" : "the policy's next visible object";
    break;
  }
  return a;
}

}  // namespace

const std::vector<std::string>& policyNames() {
  static const std::vector<std::string> names{"pilepick", "thresholds", "random", "largest-first", "highest-first"};
  return names;
}

struct EpisodeRunner::Impl {
  EpisodeSettings settings;
  Policy policy;
  Catalog catalog;
  GripperModel gripper;
  PlannerSettings planner;
  PerceiveJob job;
  std::unique_ptr<NetSegmenter> net;
  std::optional<BlockingModel> judge;
  ShapeFitter fitter;

  explicit Impl(const EpisodeSettings& s)
      : settings(s),
        policy(policyOf(s.policy)),
        catalog(Catalog::load(s.catalog)),
        gripper(loadGripperConfig(s.gripper)),
        planner(loadPlannerConfig(s.planner, plannerNames())),
        fitter(shapeFitterOf(catalog)) {
    if (s.segmenter != "oracle" && s.segmenter != "net")
      throw InputError("--segmenter", "", "\"" + s.segmenter + "\" is not a segmenter of episodes (oracle, net)");
    if (s.step_limit < 1 || s.step_limit > 1000) throw InputError("--steps", "", "must be 1..1000");
    if (s.replans < 0 || s.replans > 20) throw InputError("--replans", "", "must be 0..20");
    if (s.threads < 0 || s.threads > 256) throw InputError("--threads", "", "must be 0..256");
    job.resolution = s.resolution;
    if (s.segmenter == "net") {
      job.model = s.model;
      net = perceptionNet(job);
    }
    const auto file = s.blocking_models.find(s.segmenter);
    if (policy == Policy::Pilepick && file != s.blocking_models.end()) judge = loadBlockingModel(file->second);
  }

  // `ways` holds the frame's grasp ways once the judge needed them: deciding again past an
  // unplannable segment does not estimate every segment's grasps anew.
  Decision decide(const DecidedView& v, const TargetSpec& target, const std::string& target_class, ShapeFits& fits,
                  const std::vector<int>& unplannable, bool out_of_grasps, const std::vector<SweepAction>& futile,
                  std::optional<GraspWays>& ways, Rng& rng) const {
    const BinGeometry bin = binGeometry(*v.bin);
    if (policy == Policy::Pilepick || policy == Policy::Thresholds) {
      DecisionParams params = decisionParams(catalog, judge ? &*judge : nullptr);
      params.unplannable = unplannable;
      params.out_of_grasps = out_of_grasps;
      params.futile_sweeps = futile;
      if (judge) {
        params.blocking.shape_fits = &fits;
        if (!ways) ways = graspWays(v.segments, GraspEstimator(gripper, bin, params.grasp), *v.occupancy, settings.threads);
        params.blocking.grasp_ways = &*ways;
      }
      return DecisionMaker(gripper, bin, params).decide(target, v.segments, v.graph, &*v.occupancy);
    }
    Decision d;
    d.target_class_id = target.class_id;
    d.target_class_name = target_class;
    const GraspEstimator grasps(gripper, bin, decisionParams(catalog, nullptr).grasp);
    d.action = baselineAction(policy, v.segments, target_class, grasps, *v.occupancy, unplannable, rng);
    if (d.action.kind == ActionKind::Grasp) d.next_object = d.action.grasp.segment;
    d.evidence.push_back(d.action.reason);
    return d;
  }
};

EpisodeRunner::EpisodeRunner(const EpisodeSettings& settings) : impl_(std::make_unique<Impl>(settings)) {}
EpisodeRunner::~EpisodeRunner() = default;
const EpisodeSettings& EpisodeRunner::settings() const { return impl_->settings; }

EpisodeRecord EpisodeRunner::run(const Scene& start, const std::string& target_class, std::uint64_t seed,
                                 const std::function<void(const EpisodeStep&, const StepPictures&)>& each_step) const {
  const Impl& m = *impl_;
  const TargetSpec target = targetOf(m.catalog, target_class);
  EpisodeRecord record;
  record.target = target_class;
  record.policy = m.settings.policy;
  record.segmenter = m.settings.segmenter;

  PileSimulator sim(start.bin, m.catalog);
  for (const SceneObject& o : start.objects) sim.add(o);
  sim.settle();  // bodies added at rest go to sleep, as a settled pile's are
  Scene scene = start;
  Rng rng(seedFor(seed, 0x9011c7));
  int idle = 0;  // steps in a row that moved nothing
  std::vector<SweepAction> futile;      // sweeps that moved nothing: not repeated while others are left
  std::vector<Eigen::Vector3d> slipped; // where grasps lifted nothing
  for (int step = 0; step < m.settings.step_limit; ++step) {
    EpisodeStep s;
    s.index = step;
    scene.objects = sim.objects();
    s.objects = static_cast<int>(scene.objects.size());
    scene.camera.noise.seed = static_cast<unsigned>(seedFor(seed, static_cast<std::uint64_t>(step)));

    auto t = std::chrono::steady_clock::now();
    const Frame frame = renderScene(scene, m.catalog);
    s.times.render = seconds(t);

    t = std::chrono::steady_clock::now();
    Perception p;
    p.source = "episode";
    p.segmenter = m.settings.segmenter;
    p.frame = frame;
    p.camera = frame.camera;
    p.cloud = frame.cloud;
    p.rgb = frame.rgb;
    p.bin = scene.bin;
    PerceiveJob looking = m.job;
    looking.wanted_class = target.class_id;
    segmentAndFuse(p, looking, m.catalog, m.net.get());
    s.times.segment = seconds(t);

    t = std::chrono::steady_clock::now();
    DecidedView v;
    v.segmenter = m.settings.segmenter;
    v.camera = p.camera;
    v.bin = p.bin;
    v.segments = p.fusion.segments;
    v.graph = p.fusion.graph;
    v.rgb = p.rgb;
    v.depth = p.fusion.depth;
    v.second_look = p.second_look;
    v.occupancy = occupancyOf(p, m.settings.resolution);
    v.gripper = m.gripper;
    const BinGeometry bin = binGeometry(scene.bin);
    v.fits = m.fitter.fitAll(v.segments, {&v.camera, &v.depth}, &bin, m.settings.threads);
    s.times.perceive = seconds(t);
    s.segments = static_cast<int>(v.segments.size());
    for (const Segment& seg : v.segments) {
      s.seen.push_back(seg.class_name);
      s.target_seen = s.target_seen || (seg.class_name == target_class && !seg.hidden());
    }

    // Where a grasp slipped before, the same grasp would slip again: those segments are
    // passed over like ones without a path.
    std::vector<int> unplannable;
    for (std::size_t k = 0; k < v.segments.size(); ++k)
      for (const Eigen::Vector3d& at : slipped)
        if (!v.segments[k].hidden() && (v.segments[k].centroid - at).head<2>().norm() < 0.03) {
          unplannable.push_back(static_cast<int>(k));
          break;
        }
    // Decide, plan; when a grasp has no path, decide again without that segment.
    Path path;
    std::optional<PlanningSetup> setup;
    std::optional<GraspWays> ways;
    bool out_of_grasps = false;  // set once the step has tried as many grasps as it may
    for (int attempt = 0;; ++attempt) {
      t = std::chrono::steady_clock::now();
      v.decision = m.decide(v, target, target_class, v.fits, unplannable, out_of_grasps, futile, ways, rng);
      if (!v.second_look.empty()) v.decision.evidence.insert(v.decision.evidence.begin(), v.second_look);
      s.times.decide += seconds(t);
      const Action& action = v.decision.action;
      // A sweep with the target in sight is a push of what stands in the way, or a drag of it
      // off a wall.
      const bool push = action.kind == ActionKind::Sweep && !v.decision.instances.empty();
      s.action = action.kind == ActionKind::Sweep && action.sweep.drag ? "drag" : push ? "push" : toString(action.kind);
      s.decision = headline(v.decision, v.segments);
      s.segment = action.kind == ActionKind::Grasp ? action.grasp.segment : -1;
      s.segment_class = s.segment >= 0 ? v.segments[static_cast<std::size_t>(s.segment)].class_name : "";
      if (action.kind == ActionKind::None) break;
      t = std::chrono::steady_clock::now();
      if (!setup) setup = planningSetup(v.bin, &*v.occupancy, v.segments, v.fits, m.planner);
      path = planAction(action, m.gripper, *setup);
      s.times.plan += seconds(t);
      s.planned = path.found;
      s.plan_reason = path.reason;
      s.waypoints = static_cast<int>(path.waypoints.size());
      if (path.found) break;
      ++record.planning_failures;
      // Out of grasps to try, a policy that pushes decides once more with none left: the
      // push of what is stuck changes the pile where another look at it would not.
      const bool pushes = m.policy == Policy::Pilepick || m.policy == Policy::Thresholds;
      if (action.kind != ActionKind::Grasp || out_of_grasps || (attempt == m.settings.replans && !pushes)) break;
      s.unplanned.push_back(stepSummary(s));
      unplannable.push_back(s.segment);
      out_of_grasps = attempt == m.settings.replans;
    }
    const Action& action = v.decision.action;
    if (each_step) each_step(s, StepPictures{v, path, m.planner});

    if (!path.found) {
      record.steps.push_back(s);
      if (++idle == 2) {
        record.end = action.kind == ActionKind::None ? "nothing to do twice" : "no plan twice";
        break;
      }
      continue;
    }
    idle = 0;

    // The grasp on the true shapes: the object the segment shows, and whether the jaws,
    // where the path puts them, would close on it and hit nothing.
    std::vector<TriangleMesh> meshes;
    for (const SceneObject& o : scene.objects) meshes.push_back(objectMesh(o, m.catalog));
    int grasped = -1;
    if (action.kind == ActionKind::Grasp) {
      const std::vector<int> object_of = frameObjectsOf(p);
      s.grasped_object = s.segment < static_cast<int>(object_of.size()) ? object_of[static_cast<std::size_t>(s.segment)] : -1;
      if (s.grasped_object >= 0) {
        const GraspCheck check =
            checkGrasp(executedGrasp(path), m.gripper, s.grasped_object, meshes, {binMesh(scene.bin)});
        s.holds_on_true_shape = check.valid();
      }
      if (s.holds_on_true_shape) grasped = s.grasped_object;
      else ++record.grasps_failed_on_true_shape;
    } else {
      ++record.sweeps;
    }

    t = std::chrono::steady_clock::now();
    const std::vector<SceneObject> before = sim.objects();
    const ExecutionReport done = sim.execute(path, m.gripper, grasped);
    const std::vector<SceneObject> after = sim.objects();
    s.times.execute = seconds(t);
    s.simulated_seconds = done.simulated_time;
    s.push_stopped = done.push_stopped;
    s.peak_push_force = done.peak_push_force;
    ++record.actions;

    // After a pick, bodies after the taken one moved down an index.
    for (std::size_t i = 0, j = 0; i < before.size(); ++i) {
      if (done.removed && static_cast<int>(i) == grasped) continue;
      const SceneObject& a = before[i];
      const SceneObject& b = after[j++];
      const double moved = (b.pose.translation() - a.pose.translation()).norm();
      if (moved > 0.01) s.disturbed.push_back({static_cast<int>(i), a.class_name, moved});
      if (!outOfBin(a, scene.bin) && outOfBin(b, scene.bin)) s.fell_out.push_back({static_cast<int>(i), a.class_name, moved});
    }
    record.disturbed += static_cast<int>(s.disturbed.size());
    if (action.kind == ActionKind::Sweep && s.disturbed.empty()) futile.push_back(action.sweep);
    if (action.kind == ActionKind::Grasp && !done.removed)
      slipped.push_back(v.segments[static_cast<std::size_t>(s.segment)].centroid);
    record.fell_out += static_cast<int>(s.fell_out.size());
    if (done.removed) {
      s.removed = done.removed->class_name;
      // Right to take: of the target's class, or among what must go before one of it.
      const std::vector<std::vector<int>> direct = directBlockers(meshes);
      bool needed = s.removed == target_class;
      for (std::size_t i = 0; i < scene.objects.size() && !needed; ++i)
        if (scene.objects[i].class_name == target_class) {
          const std::vector<int> all = allBlockers(direct, static_cast<int>(i));
          needed = std::find(all.begin(), all.end(), grasped) != all.end();
        }
      s.wrong_pick = !needed;
      record.wrong_picks += s.wrong_pick;
    }
    record.steps.push_back(s);
    if (s.removed == target_class) {
      record.success = true;
      record.end = "target out";
      break;
    }
  }
  if (record.end.empty()) record.end = "step limit";
  return record;
}

std::string stepSummary(const EpisodeStep& s) {
  std::string line = s.action + (s.segment_class.empty() ? "" : " " + s.segment_class) + ": ";
  if (s.action == "none") return line + s.decision;
  if (!s.planned) return line + "no plan: " + s.plan_reason;
  if (!s.removed.empty()) return line + "took " + s.removed;
  if (s.action == "grasp") return line + (s.holds_on_true_shape ? "lifted nothing" : "slipped on the true shape");
  return line + (s.action == "push" ? "pushed" : s.action == "drag" ? "dragged" : "swept");
}

namespace {

ordered_json motions(const std::vector<ObjectMotion>& list) {
  ordered_json out = ordered_json::array();
  for (const ObjectMotion& o : list)
    out.push_back({{"object", o.object}, {"class", o.class_name}, {"moved", std::round(o.moved * 1e6) / 1e6}});
  return out;
}

}  // namespace

std::string encodeEpisodeJson(const EpisodeRecord& r) {
  ordered_json j;
  j["target"] = r.target;
  j["policy"] = r.policy;
  j["segmenter"] = r.segmenter;
  j["success"] = r.success;
  j["end"] = r.end;
  j["actions"] = r.actions;
  j["sweeps"] = r.sweeps;
  j["wrong_picks"] = r.wrong_picks;
  j["disturbed"] = r.disturbed;
  j["fell_out"] = r.fell_out;
  j["planning_failures"] = r.planning_failures;
  j["grasps_failed_on_true_shape"] = r.grasps_failed_on_true_shape;
  ordered_json steps = ordered_json::array();
  for (const EpisodeStep& s : r.steps) {
    steps.push_back({{"step", s.index},
                     {"seen", {{"objects", s.objects}, {"segments", s.segments}, {"classes", s.seen}, {"target_seen", s.target_seen}}},
                     {"decided", {{"action", s.action}, {"segment", s.segment}, {"class", s.segment_class}, {"headline", s.decision}}},
                     {"planned",
                      {{"found", s.planned}, {"reason", s.plan_reason}, {"waypoints", s.waypoints}, {"unplanned_first", s.unplanned}}},
                     {"executed",
                      {{"grasped_object", s.grasped_object},
                       {"holds_on_true_shape", s.holds_on_true_shape},
                       {"removed", s.removed},
                       {"wrong_pick", s.wrong_pick},
                       {"disturbed", motions(s.disturbed)},
                       {"fell_out", motions(s.fell_out)},
                       {"push_stopped", s.push_stopped},
                       {"peak_push_force", std::round(s.peak_push_force * 1e3) / 1e3},
                       {"simulated_seconds", std::round(s.simulated_seconds * 1e6) / 1e6}}}});
  }
  j["steps"] = steps;
  return j.dump(2) + "\n";
}

std::string encodeEpisodeTimes(const EpisodeRecord& r) {
  ordered_json steps = ordered_json::array();
  for (const EpisodeStep& s : r.steps)
    steps.push_back({{"step", s.index},
                     {"render", s.times.render},
                     {"segment", s.times.segment},
                     {"perceive", s.times.perceive},
                     {"decide", s.times.decide},
                     {"plan", s.times.plan},
                     {"execute", s.times.execute}});
  return ordered_json{{"seconds", steps}}.dump(2) + "\n";
}

}  // namespace pilepick
