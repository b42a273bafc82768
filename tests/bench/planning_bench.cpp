// Motion planning on generated piles: the grasp and sweep motions that the decision-maker
// names on settled 12-object piles seen through the oracle masks, planned three ways in the
// same run:
//   pilepick     the straight line first, RRTConnect when it collides, shortcuts (the default)
//   straight     the straight line first, RRTConnect when it collides, no shortcuts
//   rrtconnect   OMPL's plain RRTConnect, no straight line, no shortcuts (the reference)
// Times are of the whole motion (home to drop-off, or home through the sweep): collision
// world, straight contact motions, free motions and the independent validation. A query
// that fails counts against the planner unless a long run (PRM*, 10 s per free motion)
// fails too: then it is infeasible and counted apart.
//   build/release/tests/bench/planning_bench
//   BENCH_GRASPS=200 BENCH_SWEEPS=50     how many queries to gather (defaults)
//   BENCH_OMPL_LOG=DIR                   also run the first BENCH_OMPL_QUERIES (20) grasps'
//                                        free motions through ompl::tools::Benchmark with the
//                                        config's benchmark_planners, one OMPL log each in DIR
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pilepick/core/atomic_file.h"
#include "pilepick/physics/pile_simulator.h"
#include "pilepick/pipeline/plan_job.h"
#include "pilepick/planning/free_gripper.h"
#include "pilepick/planning/motion_planner.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/config/planner_config.h"
#include "pilepick/scene/scene.h"
#include "ratio_reporter.h"

using namespace pilepick;
namespace fs = std::filesystem;

namespace {

const std::string kSource = PILEPICK_SOURCE_DIR;

int envInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : fallback;
}

struct Query {
  std::shared_ptr<const DecidedView> view;
  std::string label;  // pile and target
};

struct Queries {
  std::vector<Query> grasps, sweeps;
};

// Piles dropped with seeds 1, 2, ... and every catalog class as the target, until there
// are enough distinct grasps (of different objects) and sweeps.
const Queries& queries() {
  static const Queries q = [] {
    const int want_grasps = envInt("BENCH_GRASPS", 200), want_sweeps = envInt("BENCH_SWEEPS", 50);
    const Catalog catalog = Catalog::load(kSource + "/configs/catalog.yaml");
    std::vector<std::string> pool;
    for (const ObjectClass& c : catalog.classes()) pool.push_back(c.name);
    const fs::path dir = fs::temp_directory_path() / "pilepick-planning-bench";
    fs::create_directories(dir);
    Queries out;
    for (int seed = 1; seed <= 400 && (static_cast<int>(out.grasps.size()) < want_grasps ||
                                       static_cast<int>(out.sweeps.size()) < want_sweeps);
         ++seed) {
      Scene scene;
      scene.seed = static_cast<unsigned>(seed);
      scene.camera = defaultCamera(scene.bin);
      scene.objects = dropPile(scene.bin, catalog, drawClasses(pool, 12, seed), seed).objects;
      const fs::path file = dir / ("pile_" + std::to_string(seed) + ".yaml");
      writeFileAtomically(file, encodeScene(scene));
      std::vector<int> grasped;
      bool swept = false;
      DecideJob job;
      job.perceive.scene = file.string();
      job.perceive.segmenter = "oracle";
      job.perceive.catalog = kSource + "/configs/catalog.yaml";
      job.target = pool.front();
      job.gripper = kSource + "/configs/gripper.yaml";
      job.blocking_models["oracle"] = kSource + "/datasets/models/blocking-oracle.json";
      const DecidedView perceived = perceiveView(job, catalog);  // the oracle's masks are the same for every target
      for (const std::string& target : pool) {
        job.target = target;
        auto view = std::make_shared<DecidedView>(perceived);
        decideIn(*view, job, catalog);
        const Action& a = view->decision.action;
        const std::string label = "pile " + std::to_string(seed) + " " + target;
        if (a.kind == ActionKind::Grasp && static_cast<int>(out.grasps.size()) < want_grasps &&
            std::find(grasped.begin(), grasped.end(), a.grasp.segment) == grasped.end()) {
          grasped.push_back(a.grasp.segment);
          out.grasps.push_back({view, label});
        } else if (a.kind == ActionKind::Sweep && !swept && static_cast<int>(out.sweeps.size()) < want_sweeps) {
          swept = true;  // one per pile: the sweeps for different absent targets are much alike
          out.sweeps.push_back({view, label});
        }
      }
      std::fprintf(stderr, "\rpiles %d: %zu grasps, %zu sweeps", seed, out.grasps.size(), out.sweeps.size());
    }
    std::fprintf(stderr, "\n");
    return out;
  }();
  return q;
}

PlannerSettings variant(const std::string& name) {
  PlannerSettings s = loadPlannerConfig(kSource + "/configs/planner.yaml");
  if (name == "straight") s.simplify = false;
  if (name == "rrtconnect") s.simplify = false, s.straight_first = false, s.planner = "RRTConnect";
  if (name == "long") s.planner = "PRMstar", s.time_limit = 10;
  return s;
}

Path planQuery(const Query& q, const PlannerSettings& settings) {
  return planDecision(*q.view, planningSetup(*q.view, settings));
}

struct Outcome {
  bool found = false;
  double seconds = 0;
  int rejections = 0;
  std::size_t waypoints = 0;
  std::string reason;
};

std::map<std::string, std::vector<Outcome>>& outcomes() {
  static std::map<std::string, std::vector<Outcome>> all;
  return all;
}

void plan(benchmark::State& state, const std::string& name, bool grasps) {
  const std::vector<Query>& qs = grasps ? queries().grasps : queries().sweeps;
  const PlannerSettings settings = variant(name);
  std::vector<Outcome>& results = outcomes()[name + (grasps ? "/grasp" : "/sweep")];
  results.clear();
  std::size_t i = 0;
  for (auto _ : state) {
    const Path p = planQuery(qs[i++ % qs.size()], settings);
    results.push_back({p.found, p.stats.planning_time, p.stats.validator_rejections, p.waypoints.size(), p.reason});
  }
}

void registerAll() {
  for (const bool grasps : {true, false})
    for (const char* name : {"rrtconnect", "straight", "pilepick"}) {
      const std::size_t n = grasps ? queries().grasps.size() : queries().sweeps.size();
      if (n == 0) continue;
      benchmark::RegisterBenchmark((std::string("planning/") + name + (grasps ? "/grasp" : "/sweep")).c_str(),
                                   [name, grasps](benchmark::State& s) { plan(s, name, grasps); })
          ->Iterations(static_cast<benchmark::IterationCount>(n))
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5))];
}

// The success rates over feasible queries, the time percentiles and the validator's count.
void summarise() {
  const PlannerSettings long_run = variant("long");
  for (const char* kind : {"grasp", "sweep"}) {
    const std::vector<Query>& qs = std::string(kind) == "grasp" ? queries().grasps : queries().sweeps;
    std::vector<char> infeasible(qs.size(), 0);
    for (std::size_t i = 0; i < qs.size(); ++i) {
      bool failed = false;
      for (const auto& [name, results] : outcomes())
        if (name.find(kind) != std::string::npos && i < results.size() && !results[i].found) failed = true;
      if (failed && !planQuery(qs[i], long_run).found) infeasible[i] = 1;
    }
    const long n_infeasible = std::count(infeasible.begin(), infeasible.end(), 1);
    std::printf("\n%s queries: %zu (%ld infeasible: PRM* with 10 s finds no path either)\n", kind, qs.size(), n_infeasible);
    std::printf("  %-12s %10s %10s %10s %12s %10s\n", "planner", "success", "median ms", "p95 ms", "rejections", "waypoints");
    for (const auto& [name, results] : outcomes()) {
      if (name.find(kind) == std::string::npos) continue;
      int ok = 0, feasible = 0, rejections = 0;
      double waypoints = 0;
      std::vector<double> times;
      for (std::size_t i = 0; i < results.size(); ++i) {
        rejections += results[i].rejections;
        times.push_back(1000 * results[i].seconds);
        if (infeasible[i] && name.rfind("pilepick", 0) == 0)
          std::fprintf(stderr, "  infeasible, %s: %s\n", qs[i].label.c_str(), results[i].reason.c_str());
        if (infeasible[i]) continue;
        ++feasible;
        if (results[i].found) ++ok, waypoints += results[i].waypoints;
        else std::fprintf(stderr, "  %s failed on %s: %s\n", name.c_str(), qs[i].label.c_str(), results[i].reason.c_str());
      }
      std::printf("  %-12s %9.1f%% %10.1f %10.1f %12d %10.1f\n", name.substr(0, name.find('/')).c_str(),
                  feasible ? 100.0 * ok / feasible : 100.0, percentile(times, 0.5), percentile(times, 0.95), rejections,
                  ok ? waypoints / ok : 0.0);
    }
  }
}

// OMPL's own benchmark over the first grasps' free motions, for Planner Arena.
void omplBenchmark(const std::string& dir) {
  const std::vector<std::string> planners = benchmarkPlanners(kSource + "/configs/planner.yaml");
  const PlannerSettings settings = variant("pilepick");
  const int count = std::min<int>(envInt("BENCH_OMPL_QUERIES", 20), static_cast<int>(queries().grasps.size()));
  fs::create_directories(dir);
  for (int i = 0; i < count; ++i) {
    const Query& q = queries().grasps[i];
    const PlanningSetup setup = planningSetup(*q.view, settings);
    const FreeGripper robot(q.view->gripper, setup.workspace_min, setup.workspace_max);
    const MotionPlanner planner(robot, q.view->gripper, setup.settings);
    char name[32];
    std::snprintf(name, sizeof name, "grasp_%03d", i);
    const std::string log = (fs::path(dir) / (std::string(name) + ".log")).string();
    if (planner.benchmarkFreeMotion(q.view->decision.action, setup.scene, planners, envInt("BENCH_OMPL_RUNS", 10), name, log))
      std::printf("OMPL benchmark of %s (%s) -> %s\n", name, q.label.c_str(), log.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  registerAll();
  pilepick::bench::RatioReporter reporter({"rrtconnect"});
  benchmark::RunSpecifiedBenchmarks(&reporter);
  summarise();
  if (const char* dir = std::getenv("BENCH_OMPL_LOG")) omplBenchmark(dir);
  benchmark::Shutdown();
}
