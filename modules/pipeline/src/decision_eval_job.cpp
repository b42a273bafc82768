#include "pilepick/pipeline/decision_eval_job.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <tuple>

#include <nlohmann/json.hpp>

#include "pilepick/config/decision_eval_config.h"
#include "pilepick/config/gripper_config.h"
#include "pilepick/config/planner_config.h"
#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"
#include "pilepick/core/parallel.h"
#include "pilepick/core/progress.h"
#include "pilepick/core/read_file.h"
#include "pilepick/core/random.h"
#include "pilepick/decision/decision_maker.h"
#include "pilepick/decision/grasp_ways.h"
#include "pilepick/evaluate/path_truth.h"
#include "pilepick/evaluate/true_shapes.h"
#include "pilepick/physics/pile_simulator.h"
#include "pilepick/pipeline/blocking_model_file.h"
#include "pilepick/pipeline/data_folder.h"
#include "pilepick/pipeline/decide_job.h"
#include "pilepick/pipeline/generated_pile.h"
#include "pilepick/pipeline/perception_defaults.h"
#include "pilepick/pipeline/perceive_job.h"
#include "pilepick/pipeline/plan_job.h"
#include "pilepick/planning/motion_planner.h"
#include "pilepick/pipeline/truth_ablation.h"
#include "pilepick/scene/scene.h"
#include "pilepick/segment/net_segmenter.h"
#include "pilepick/sensor/depth_camera.h"
#include "decision_eval_partial.h"
#include "mask_matching.h"

namespace pilepick {
namespace {

struct Pile {
  std::string scene_text;  // the scene file: what the pile is, to the last digit
  Scene scene;
  Frame frame;
  std::vector<TriangleMesh> meshes;
  std::vector<TriangleMesh> obstacles;
  std::vector<std::vector<int>> blockers;
  std::vector<std::vector<int>> lift_blockers;  // blockers without mutual interlocks: what liftability asks
  std::vector<std::string> classes;             // [i]: object i's class
  std::vector<double> visible_fraction;
  std::string target;
};

std::string pileFileName(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "pile_%03d.yaml", index);
  return name;
}

// Pile `index` as an earlier run saved it in `piles_dir`, refused unless this config
// would have dropped it: its seed, and no class the config does not draw for it (the drop
// may lose objects, never add any).
std::pair<std::string, Scene> savedPile(const DecisionEvalConfig& cfg, const Catalog& catalog, int index,
                                        std::uint64_t seed, const std::string& piles_dir) {
  const std::string file = (std::filesystem::path(piles_dir) / pileFileName(index)).string();
  const std::string run = "pile " + std::to_string(index) + " of " + cfg.name;
  if (!std::filesystem::exists(file))
    throw InputError(file, "", "missing: " + run + " was not saved there (eval-decisions --scenes saves every pile)");
  std::string text = readWholeFile(file);
  Scene scene = parseScene(text, file, catalog);
  if (scene.seed != static_cast<unsigned>(seed))
    throw InputError(file, "seed",
                     std::to_string(scene.seed) + ", but " + run + " has seed " +
                         std::to_string(static_cast<unsigned>(seed)) + ": a pile of another run");
  const std::vector<std::string> drawn = drawClasses(cfg.classes, cfg.objects, seed);
  std::multiset<std::string> left(drawn.begin(), drawn.end());
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const auto at = left.find(scene.objects[k].class_name);
    if (at == left.end())
      throw InputError(file, "objects[" + std::to_string(k) + "].class",
                       "'" + scene.objects[k].class_name + "' is not among the classes " + run +
                           " draws: a pile of another config");
    left.erase(at);
  }
  return {std::move(text), std::move(scene)};
}

// Pile `index` is dropped, or read from `piles_dir` where an earlier run saved it. Either
// way it is what its scene file says, to the last digit, so a replay sees the same pile.
PileRecipe recipeOf(const DecisionEvalConfig& cfg) {
  return {cfg.seed, cfg.classes, cfg.objects, cfg.camera_max_tilt_deg, cfg.hidden_target_share, cfg.noise, cfg.arrangements};
}

Pile makePile(const DecisionEvalConfig& cfg, const Catalog& catalog, int index, const std::string& piles_dir) {
  Pile pile;
  const std::uint64_t seed = seedFor(cfg.seed, static_cast<std::uint64_t>(index));
  if (piles_dir.empty()) {
    pile.scene_text = encodeScene(droppedPile(recipeOf(cfg), catalog, index));
    pile.scene = parseScene(pile.scene_text, "pile " + std::to_string(index), catalog);
  } else {
    std::tie(pile.scene_text, pile.scene) = savedPile(cfg, catalog, index, seed, piles_dir);
  }
  pile.frame = renderScene(pile.scene, catalog);
  for (const auto& o : pile.scene.objects) pile.meshes.push_back(objectMesh(o, catalog));
  pile.obstacles.push_back(binMesh(pile.scene.bin));
  pile.blockers = directBlockers(pile.meshes);
  pile.lift_blockers = withoutInterlocks(pile.blockers);
  for (const auto& o : pile.scene.objects) pile.classes.push_back(o.class_name);
  for (std::size_t i = 0; i < pile.frame.objects.size(); ++i) {
    const std::size_t full = countPixels(pile.frame.objects[i].full);
    pile.visible_fraction.push_back(full ? static_cast<double>(countPixels(pile.frame.visibleMask(i))) / full : 0.0);
  }
  pile.target = pileTarget(pile.scene, pile.frame, recipeOf(cfg), index);
  return pile;
}

// The true object segment `s` stands for; -1 for none or no segment.
int objectOf(const std::vector<int>& object_of, int s) {
  return s >= 0 && s < static_cast<int>(object_of.size()) ? object_of[s] : -1;
}

struct PileScore {
  DecisionTally tally;
  std::vector<std::string> grasp_failures;  // why each of the top three grasps fails, when none holds
  Path path;                                // the planned motion of the action, if it moves
  PathTruth truth;                          // what that path touches on the true shapes
};

// Whether a path was found and what it touches of the true shapes: for a grasp any object
// but the grasped one, for a sweep the fixtures.
void scorePath(const Pile& pile, const std::vector<int>& object_of, const Path& path, const GripperModel& gripper,
               const PlanningSetup& setup, PileScore& score) {
  DecisionTally& t = score.tally;
  t.plans_asked = 1;
  t.planning_seconds.push_back(path.stats.planning_time);
  if (!path.found) return;
  t.plans_found = 1;
  std::vector<OrientedBox> fixtures;
  for (const Fixture& f : setup.scene.fixtures) fixtures.push_back(f.box);
  score.truth = checkPathOnTruth(path, gripper, objectOf(object_of, path.segment), pile.meshes, fixtures);
  if (path.action == ActionKind::Grasp) {
    t.grasp_paths = 1;
    t.grasp_paths_touching = score.truth.touches;
  } else {
    t.sweep_paths = 1;
    t.sweep_paths_touching = score.truth.touches;
  }
}

PileScore scorePile(const Pile& pile, const std::vector<int>& object_of, const Decision& d, const GripperModel& gripper) {
  PileScore score;
  DecisionTally& t = score.tally;
  t.piles = 1;
  const auto& objects = pile.scene.objects;
  double best_visible = 0;
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].class_name == pile.target) best_visible = std::max(best_visible, pile.visible_fraction[i]);
  const bool visible = best_visible > 0, visible10 = best_visible >= 0.1;
  // Found: the segment the target chooser ranked first is an object of the class. The pick
  // may then lead to another segment of the class (Decision::target), which the picking
  // order is scored against.
  const int chosen_object = d.instances.empty() ? -1 : objectOf(object_of, d.instances.front().segment);
  const bool found = chosen_object >= 0 && objects[chosen_object].class_name == pile.target;
  const int target_object = objectOf(object_of, d.target);
  t.target_visible = visible;
  t.target_visible10 = visible10;
  t.found_visible = visible && found;
  t.found_visible10 = visible10 && found;
  t.hidden_piles = !visible;

  const Action& a = d.action;
  if (a.kind == ActionKind::Sweep) {
    t.correct_pick = !visible;
    t.sweeps_when_visible = visible;
    t.sweeps_when_hidden = !visible;
  } else {
    // Which object the decision names, whether or not the gripper found a hold on it.
    const int g = objectOf(object_of, d.next_object);
    t.correct_pick = rightPick(g, pile.classes, pile.target, pile.blockers, pile.lift_blockers);
  }
  t.no_grasp = a.kind == ActionKind::None && d.next_object >= 0;
  if (a.kind == ActionKind::Grasp) {
    const int g = objectOf(object_of, a.grasp.segment);
    // Grasp validity on the true shapes: any of the three best feasible candidates holds.
    t.grasps = 1;
    std::vector<std::string> failures;
    for (const GraspCandidate& c : a.grasp.candidates) {
      if (!c.feasible) continue;
      const GraspCheck check = g >= 0 ? checkGrasp(c, gripper, g, pile.meshes, pile.obstacles) : GraspCheck{};
      if (check.valid()) {
        t.valid_top3 = 1;
        break;
      }
      failures.push_back(g >= 0 ? check.reason : "no true object");
      if (failures.size() == 3) break;
    }
    if (!t.valid_top3) score.grasp_failures = std::move(failures);
  }

  if (found) {
    t.ltd_scored = 1;
    const std::vector<int> truth = target_object >= 0 ? allBlockers(pile.blockers, target_object) : std::vector<int>{};
    std::vector<int> removed_order;
    bool ok = target_object >= 0 && objects[target_object].class_name == pile.target && !d.order.empty() &&
              objectOf(object_of, d.order.back()) == target_object;
    for (std::size_t k = 0; ok && k + 1 < d.order.size(); ++k) {
      const int o = objectOf(object_of, d.order[k]);
      if (o < 0) ok = false;
      else removed_order.push_back(o);
    }
    std::vector<int> sorted = removed_order;
    std::sort(sorted.begin(), sorted.end());
    ok = ok && sorted == truth;
    std::vector<char> removed(objects.size(), 0);
    for (std::size_t k = 0; ok && k < removed_order.size(); ++k) {
      ok = liftable(removed_order[k], pile.lift_blockers, removed);
      removed[removed_order[k]] = 1;
    }
    t.ltd_exact = ok && liftable(target_object, pile.lift_blockers, removed);
  }
  return score;
}

// One line of the per-pile record.
std::string pileLine(int index, const std::string& segmenter, const Pile& pile, const Perception& p,
                     const std::vector<int>& object_of, const Decision& d, const PileScore& score) {
  const DecisionTally& t = score.tally;
  auto nameOf = [&](int s) -> nlohmann::json {
    if (s < 0 || s >= static_cast<int>(p.fusion.segments.size())) return nullptr;
    return {{"segment", s}, {"class", p.fusion.segments[s].class_name}, {"true_object", objectOf(object_of, s)}};
  };
  nlohmann::json order = nlohmann::json::array(), picks = nlohmann::json::array();
  for (const int s : d.order) order.push_back(nameOf(s));
  // Each candidate pick with whether taking it would have been right: where the right
  // picks stood among the judge's odds.
  for (const PickOdds& c : d.likely_picks) {
    nlohmann::json pick = nameOf(c.segment);
    pick["free"] = c.free;
    pick["useful"] = c.useful;
    pick["p_right"] = c.right;
    pick["features"] = c.features;
    pick["right"] = rightPick(objectOf(object_of, c.segment), pile.classes, pile.target, pile.blockers, pile.lift_blockers);
    picks.push_back(std::move(pick));
  }
  // The truth beside the decision, in true object indices: what blocks the target (the
  // one perception found, else the first of its class) and what blocks the named object.
  int target = objectOf(object_of, d.target);
  for (std::size_t i = 0; i < pile.scene.objects.size() && target < 0; ++i)
    if (pile.scene.objects[i].class_name == pile.target) target = static_cast<int>(i);
  nlohmann::json truth = nullptr;
  if (target >= 0) {
    truth = {{"target_object", target}, {"target_blockers", pile.blockers[target]},
             {"target_all_blockers", allBlockers(pile.blockers, target)}};
    truth["object_classes"] = pile.classes;
    truth["object_blockers"] = pile.blockers;
    truth["object_lift_blockers"] = pile.lift_blockers;
    const int named = objectOf(object_of, d.next_object);
    if (named >= 0) truth["named_blockers"] = pile.blockers[named];
  }
  // Each blocking edge the decision used, with whether the true shapes agree.
  nlohmann::json edges = nlohmann::json::array();
  for (const BlockingEdge& e : d.blocking) {
    const int a = objectOf(object_of, e.blocker), b = objectOf(object_of, e.blocked);
    const bool real = a >= 0 && b >= 0 && std::binary_search(pile.blockers[b].begin(), pile.blockers[b].end(), a);
    edges.push_back({{"blocker", a}, {"blocked", b}, {"reason", toString(e.reason)}, {"dropped", e.cycle_broken},
                     {"true", real}, {"evidence", e.evidence}});
  }
  // No times: the records are the same whatever the machine and its load.
  nlohmann::json plan = nullptr;
  if (d.action.kind != ActionKind::None)
    plan = {{"found", score.path.found},
            {"reason", score.path.reason},
            {"waypoints", score.path.waypoints.size()},
            {"touches", score.path.found ? nlohmann::json(score.truth.what) : nlohmann::json(nullptr)}};
  return nlohmann::json({{"pile", index}, {"segmenter", segmenter}, {"target", pile.target},
                         {"target_visible", t.target_visible == 1}, {"found", t.found_visible == 1},
                         {"action", toString(d.action.kind)},
                         {"tool", d.action.kind == ActionKind::Grasp ? nlohmann::json(toString(d.action.grasp.tool)) : nlohmann::json(nullptr)},
                         {"next_object", nameOf(d.next_object)},
                         {"correct", t.correct_pick == 1}, {"grasp_holds", t.grasps ? nlohmann::json(t.valid_top3 == 1) : nlohmann::json(nullptr)},
                         {"order", order}, {"order_exact", t.ltd_scored ? nlohmann::json(t.ltd_exact == 1) : nlohmann::json(nullptr)},
                         {"reason", d.action.reason}, {"truth", truth}, {"edges", edges}, {"grasp_failures", score.grasp_failures},
                         {"target_segment", d.target}, {"segment_objects", object_of}, {"likely_picks", picks},
                         {"plan", plan}})
      .dump();
}

// Every candidate blocking pair of a frame, one CSV row each, labelled by the true shapes.
void pairRows(int index, const std::string& segmenter, const Pile& pile, const Perception& p,
              const std::vector<int>& object_of, const BlockingParams& params, std::vector<std::string>& rows) {
  for (const BlockingPair& c : blockingCandidates(p.fusion.segments, p.fusion.graph, params)) {
    const int a = objectOf(object_of, c.blocker), b = objectOf(object_of, c.blocked);
    const bool real = a >= 0 && b >= 0 && std::binary_search(pile.blockers[b].begin(), pile.blockers[b].end(), a);
    std::string row = segmenter + "," + std::to_string(index) + "," + std::to_string(c.blocker) + "," +
                      std::to_string(c.blocked) + "," + std::to_string(a) + "," + std::to_string(b) + "," + (real ? "1" : "0");
    for (const double f : c.features) {
      char num[32];
      std::snprintf(num, sizeof num, ",%.9g", f);
      row += num;
    }
    rows.push_back(std::move(row));
  }
}

}  // namespace

std::string blockingPairsHeader() {
  std::string h = "segmenter,pile,blocker,blocked,blocker_object,blocked_object,blocks";
  for (const auto& f : blockingFeatureNames()) h += "," + f;
  return h;
}

std::vector<std::pair<std::string, DecisionTally>> evaluateDecisions(const std::string& config_path,
                                                                     const std::string& catalog_path, int threads,
                                                                     const DecisionEvalRecords& records,
                                                                     const std::string& piles_dir,
                                                                     const DecisionEvalOverrides& overrides) {
  const Catalog catalog = Catalog::load(catalog_path);
  std::vector<std::string> segmenters{"oracle", "net"};
  segmenters.insert(segmenters.end(), truthAblationNames().begin(), truthAblationNames().end());
  DecisionEvalConfig cfg = loadDecisionEvalConfig(config_path, catalog.classNames(), segmenters);
  if (!overrides.model.empty()) cfg.model = overrides.model;
  if (overrides.first_pile) cfg.first_pile = *overrides.first_pile;
  if (overrides.piles) cfg.piles = *overrides.piles;
  for (const auto& [segmenter, file] : overrides.blocking_models) {
    if (std::find(cfg.segmenters.begin(), cfg.segmenters.end(), segmenter) == cfg.segmenters.end())
      throw InputError("--blocking-model", segmenter, "the config " + config_path + " does not run this segmenter");
    if (file == "none") cfg.blocking_models.erase(segmenter);
    else cfg.blocking_models[segmenter] = file;
  }
  const GripperModel gripper = loadGripperConfig(dataFile(cfg.gripper));
  const PlannerSettings planner = loadPlannerConfig(dataFile("configs/planner.yaml"), plannerNames());
  std::unique_ptr<NetSegmenter> net;
  PerceiveJob job;
  if (cfg.score_threshold) job.score_threshold = static_cast<float>(*cfg.score_threshold);
  if (cfg.mask_threshold) job.mask_threshold = static_cast<float>(*cfg.mask_threshold);
  if (cfg.seen_threshold) job.seen_threshold = static_cast<float>(*cfg.seen_threshold);
  job.mask_reach = cfg.mask_reach_px;
  if (cfg.wanted_score) job.wanted_score = static_cast<float>(*cfg.wanted_score);
  if (cfg.second_look_below) job.second_look_below = static_cast<float>(*cfg.second_look_below);
  if (cfg.on_target_score) job.on_target_score = static_cast<float>(*cfg.on_target_score);
  if (std::any_of(cfg.segmenters.begin(), cfg.segmenters.end(), runsTheNet)) {
    for (const std::string& file : modelFiles(cfg.model.empty() ? kPerceptionModel : cfg.model)) job.model += (job.model.empty() ? "" : ",") + dataFile(file);
    net = perceptionNet(job);
  }
  std::vector<std::pair<std::string, DecisionTally>> runs;
  for (const auto& s : cfg.segmenters) runs.emplace_back(s, DecisionTally{});
  std::map<std::string, BlockingModel> judges;
  for (const auto& [segmenter, file] : cfg.blocking_models) judges.emplace(segmenter, loadBlockingModel(dataFile(file)));
  std::vector<DecisionParams> params;  // by run
  for (const auto& run : runs) {
    // An ablation of the net is judged as the net is, unless the config names its own judge.
    auto judge = judges.find(run.first);
    if (judge == judges.end() && runsTheNet(run.first)) judge = judges.find("net");
    params.push_back(decisionParams(catalog, judge != judges.end() ? &judge->second : nullptr));
  }
  const ShapeFitter fitter = shapeFitterOf(catalog);
  // What a pile's records depend on; its index is in its file's name.
  const std::string run =
      nlohmann::json({{"config", readWholeFile(config_path)}, {"catalog", readWholeFile(catalog_path)}, {"model", cfg.model},
                      {"judges", cfg.blocking_models}, {"piles_from", piles_dir}, {"lines", records.piles != nullptr},
                      {"scenes", records.scenes != nullptr}, {"pairs", records.pairs != nullptr}})
          .dump();
  auto partialFile = [&](int i) {
    char name[32];
    std::snprintf(name, sizeof name, "pile_%05d.json", i);
    return (std::filesystem::path(records.partial) / name).string();
  };
  // Piles run in parallel; what each records is put in pile order afterwards.
  std::vector<PileRecords> done(static_cast<std::size_t>(cfg.piles));
  Progress progress("piles", static_cast<std::size_t>(cfg.piles), cfg.piles < 5);
  forEachIndex(done.size(), threads, [&](std::size_t k) {
    const int i = cfg.first_pile + static_cast<int>(k);
    PileRecords& out = done[k];
    if (!records.partial.empty()) {
      if (auto kept = readPileRecords(partialFile(i), run, runs.size())) {
        out = std::move(*kept);
        progress.tick();
        return;
      }
    }
    const Pile pile = makePile(cfg, catalog, i, piles_dir);
    if (records.scenes) out.scene = pile.scene_text;
    const TargetSpec target = targetOf(catalog, pile.target);
    const BinGeometry bin = binGeometry(pile.scene.bin);
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const std::string& segmenter = runs[r].first;
      Perception p;
      p.source = cfg.name;
      p.segmenter = segmenter;
      p.frame = pile.frame;
      p.camera = pile.frame.camera;
      p.cloud = pile.frame.cloud;
      p.rgb = pile.frame.rgb;
      p.bin = pile.scene.bin;
      PerceiveJob looking = job;
      looking.wanted_class = target.class_id;
      segmentAndFuse(p, looking, catalog, net.get());
      const OccupancyMap occupancy = occupancyOf(p, job.resolution);
      DecisionParams pile_params = params[r];
      // The tool scores the pick the decision names: a push, the loop's way out when that
      // pick has no grasp, would hide the miss it scores as "no grasp".
      pile_params.push_when_stuck = false;
      ShapeFits fits;
      // The grasp ways the judge weighs are the ones the pairs record: estimated once.
      std::optional<GraspWays> ways;
      if (pile_params.blocking.model || records.pairs) {
        fits = fitter.fitAll(p.fusion.segments, {&p.camera, &p.fusion.depth}, &bin);
        pile_params.blocking.shape_fits = &fits;
        ways = graspWays(p.fusion.segments, GraspEstimator(gripper, bin, pile_params.grasp), occupancy);
        if (pile_params.blocking.model) pile_params.blocking.grasp_ways = &*ways;
      }
      const DecisionMaker maker(gripper, bin, pile_params);
      const Decision d = maker.decide(target, p.fusion.segments, p.fusion.graph, &occupancy);
      const std::vector<int> object_of = frameObjectsOf(p);
      PileScore score = scorePile(pile, object_of, d, gripper);
      if (d.action.kind != ActionKind::None) {
        // The motion on the perceived occupancy, then swept against the true shapes.
        if (fits.fits.empty()) fits = fitter.fitAll(p.fusion.segments, {&p.camera, &p.fusion.depth}, &bin);
        const PlanningSetup setup = planningSetup(p.bin, &occupancy, p.fusion.segments, fits, planner);
        const Path path = planAction(d.action, gripper, setup);
        score.path = path;
        scorePath(pile, object_of, path, gripper, setup, score);
      }
      if (records.piles) out.lines.push_back(pileLine(i, segmenter, pile, p, object_of, d, score));
      if (records.pairs) {
        BlockingParams blocking = pile_params.blocking;
        blocking.grasp_ways = &*ways;
        pairRows(i, segmenter, pile, p, object_of, blocking, out.pairs);
      }
      out.tallies.push_back(score.tally);
    }
    if (!records.partial.empty()) writeFileAtomically(partialFile(i), encodePileRecords(out, run));
    progress.tick();
  });
  for (std::size_t k = 0; k < done.size(); ++k) {
    PileRecords& pile = done[k];
    for (std::size_t r = 0; r < runs.size(); ++r) runs[r].second += pile.tallies[r];
    if (records.scenes) records.scenes->emplace_back(pileFileName(cfg.first_pile + static_cast<int>(k)), std::move(pile.scene));
    if (records.piles) records.piles->insert(records.piles->end(), pile.lines.begin(), pile.lines.end());
    if (records.pairs) records.pairs->insert(records.pairs->end(), pile.pairs.begin(), pile.pairs.end());
  }
  progress.finish();
  return runs;
}

}  // namespace pilepick
