// pilepick decide SCENE.yaml|--perception DIR --target CLASS --out DIR
#include <iostream>
#include <memory>

#include "commands.h"
#include "pilepick/pipeline/data_folder.h"
#include "pilepick/pipeline/decide_job.h"

namespace pilepick::cli {

void addDecide(CLI::App& app) {
  auto job = std::make_shared<DecideJob>();
  job->perceive.catalog = defaultCatalog();
  job->perceive.model = defaultModel();
  job->gripper = dataFile("configs/gripper.yaml");
  CLI::App* cmd = app.add_subcommand("decide", "The next action and the picking order that fetch a target class");
  cmd->add_option("scene", job->perceive.scene, "Scene YAML, perceived first (or checked against --perception)");
  cmd->add_option("--perception", job->perception, "Folder written by `pilepick perceive`");
  cmd->add_option("--target", job->target, "Class to fetch")->required();
  cmd->add_option("--segmenter", job->perceive.segmenter, "oracle | net | cluster, for a scene (default oracle)")
      ->check(CLI::IsMember({"oracle", "net", "cluster"}));
  cmd->add_option("--model", job->perceive.model, "Model file of the net segmenter (FILE,FILE...: an ensemble)")->capture_default_str();
  cmd->add_option("--mask-threshold", job->perceive.mask_threshold, "Net only: full-mask probability where a mask ends")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 0.99));
  cmd->add_option("--mask-reach", job->perceive.mask_reach,
                  "Net only: pixels beyond its full mask a mask may still own seen surface (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 50));
  for (const char* s : {"oracle", "net"}) job->blocking_models[s] = defaultBlockingModel(s);
  cmd->add_option("--blocking-model", job->blocking_model,
                  "Learned blocking judge (train-blocking); default: the built-in one of the segmenter "
                  "(datasets/models/blocking-SEGMENTER.json); \"none\": the thresholds");
  cmd->add_option("--gripper", job->gripper, "Gripper (YAML)")->capture_default_str();
  cmd->add_option("--catalog", job->perceive.catalog, "Object catalog (YAML)")->capture_default_str();
  cmd->add_option("--out", job->out, "Output folder: decision.json, decision.png")->required();
  cmd->callback([job] {
    if (job->perceive.scene.empty() && job->perception.empty())
      throw CLI::ValidationError("decide", "give a scene or --perception");
    const Decision d = runDecideJob(*job);
    std::cout << "decided: " << toString(d.action.kind) << " -> " << job->out << "/decision.json\n";
  });
}

}  // namespace pilepick::cli
