// pilepick plan SCENE.yaml|--perception DIR --target CLASS --out DIR
#include <iostream>
#include <memory>

#include "commands.h"
#include "pilepick/pipeline/data_folder.h"
#include "pilepick/pipeline/plan_job.h"

namespace pilepick::cli {

void addPlan(CLI::App& app) {
  auto job = std::make_shared<PlanJob>();
  auto seed = std::make_shared<long>(-1);
  DecideJob& decide = job->decide;
  decide.perceive.catalog = defaultCatalog();
  decide.perceive.model = defaultModel();
  decide.gripper = dataFile("configs/gripper.yaml");
  job->planner = dataFile("configs/planner.yaml");
  for (const char* s : {"oracle", "net"}) decide.blocking_models[s] = defaultBlockingModel(s);
  CLI::App* cmd = app.add_subcommand("plan", "Perceive, decide and plan a collision-free motion for the decided grasp or sweep");
  cmd->add_option("scene", decide.perceive.scene, "Scene YAML, perceived first (or checked against --perception)");
  cmd->add_option("--perception", decide.perception, "Folder written by `pilepick perceive` (a recorded cloud's too)");
  cmd->add_option("--target", decide.target, "Class to fetch")->required();
  cmd->add_option("--segmenter", decide.perceive.segmenter, "oracle | net | cluster, for a scene (default oracle)")
      ->check(CLI::IsMember({"oracle", "net", "cluster"}));
  cmd->add_option("--model", decide.perceive.model, "Model file of the net segmenter")->capture_default_str();
  cmd->add_option("--planner", job->planner, "Planner settings (YAML)")->capture_default_str();
  cmd->add_option("--seed", *seed, "The sampling planner's seed (default: the planner file's)")->check(CLI::Range(0L, 4294967295L));
  cmd->add_option("--gripper", decide.gripper, "Gripper (YAML)")->capture_default_str();
  cmd->add_option("--catalog", decide.perceive.catalog, "Object catalog (YAML)")->capture_default_str();
  cmd->add_option("--out", job->out, "Output folder: plan.json, path.ply, plan.png, decision.json, decision.png")->required();
  cmd->callback([job, seed] {
    if (job->decide.perceive.scene.empty() && job->decide.perception.empty())
      throw CLI::ValidationError("plan", "give a scene or --perception");
    if (*seed >= 0) job->seed = static_cast<std::uint32_t>(*seed);
    const PlanResult r = runPlanJob(*job);
    if (r.path.found)
      std::cout << "planned: " << toString(r.path.action) << ", " << r.path.waypoints.size() << " waypoints in "
                << static_cast<long>(1000 * r.path.stats.planning_time + 0.5) << " ms -> " << job->out << "/plan.json\n";
    else
      std::cout << "no path: " << r.path.reason << " -> " << job->out << "/plan.json\n";
  });
}

}  // namespace pilepick::cli
