// pilepick episode SCENE.yaml|--seed N|--bench CONFIG --pile I [--target CLASS] [--policy NAME] [--segmenter oracle|net] --out DIR
#include <iostream>
#include <memory>

#include "commands.h"
#include "pilepick/loop/episode_job.h"

namespace pilepick::cli {

void addEpisode(CLI::App& app) {
  auto job = std::make_shared<EpisodeJob>();
  auto seed = std::make_shared<long>(-1);
  job->settings = defaultEpisodeSettings();
  EpisodeSettings& s = job->settings;
  CLI::App* cmd = app.add_subcommand(
      "episode", "Closed loop in simulation: look, decide, plan, move the gripper in Bullet, look again, until the target is out");
  cmd->add_option("scene", job->scene, "Scene YAML (its objects settle first)");
  cmd->add_option("--seed", *seed, "Drop a pile of --objects random classes with this seed instead")->check(CLI::Range(0L, 4294967295L));
  cmd->add_option("--objects", job->objects, "Objects of a dropped pile")->capture_default_str();
  cmd->add_option("--bench", job->bench, "Or replay a pile of this bench config (with --pile): its target, seed and step limit");
  cmd->add_option("--pile", job->pile, "Index of the bench's pile");
  cmd->add_option("--target", job->target, "Class to fetch (a bench pile's own when not given)");
  cmd->add_option("--policy", s.policy, "pilepick | thresholds | random | largest-first | highest-first")->capture_default_str();
  cmd->add_option("--segmenter", s.segmenter, "oracle | net")->capture_default_str();
  cmd->add_option("--steps", s.step_limit, "Actions at most")->capture_default_str();
  cmd->add_option("--replans", s.replans, "Decisions taken again in a step when a grasp has no path")->capture_default_str();
  cmd->add_option("--threads", s.threads, "Threads of a step's shape fits and grasps (0: all cores); the episode does not depend on them")
      ->capture_default_str();
  cmd->add_option("--model", s.model, "Model file of the net segmenter")->capture_default_str();
  cmd->add_option("--catalog", s.catalog, "Object catalog (YAML)")->capture_default_str();
  cmd->add_option("--out", job->out, "Output folder: episode.json, times.json, contact.png, steps/")->required();
  cmd->callback([job, seed] {
    if (*seed >= 0) job->seed = static_cast<std::uint64_t>(*seed);
    const EpisodeRecord r = runEpisodeJob(*job);
    std::cout << (r.success ? "success" : "failure") << ": " << r.end << " after " << r.actions << " action(s) ("
              << r.sweeps << " sweep(s), " << r.wrong_picks << " wrong pick(s)) -> " << job->out << "/episode.json\n";
  });
}

}  // namespace pilepick::cli
