// pilepick bench --config configs/bench/NAME.yaml --out DIR [--threads N] [--shard K/N] [--resume]
// pilepick bench merge DIR... --out DIR
#include <iostream>
#include <memory>
#include <tuple>

#include "commands.h"
#include "pilepick/core/error.h"
#include "pilepick/loop/bench_job.h"

namespace pilepick::cli {

void addBench(CLI::App& app) {
  auto job = std::make_shared<BenchJob>();
  auto shard = std::make_shared<std::string>();
  job->settings = defaultEpisodeSettings();
  EpisodeSettings& s = job->settings;
  CLI::App* cmd = app.add_subcommand(
      "bench", "Closed-loop episodes on generated piles, every policy of the config on the same piles: report.json/.md/.html");
  cmd->add_option("--config", job->config, "Bench config (configs/bench/NAME.yaml)");
  cmd->add_option("--out", job->out, "Output folder");
  cmd->add_option("--threads", job->threads, "Piles run in parallel (0: all cores)")->check(CLI::Range(0, 256));
  cmd->add_option("--shard", *shard, "K/N: run only piles i with i mod N = K (default: from Slurm's or Open MPI's environment)");
  cmd->add_flag("--resume", job->resume, "Go on with the episodes a killed run left in --out");
  cmd->add_option("--model", s.model, "Model file of the net segmenter")->capture_default_str();
  cmd->add_option("--catalog", s.catalog, "Object catalog (YAML)")->capture_default_str();

  auto dirs = std::make_shared<std::vector<std::string>>();
  auto merged = std::make_shared<std::string>();
  CLI::App* merge = cmd->add_subcommand("merge", "Merge the shards' folders into one report");
  merge->add_option("dirs", *dirs, "Folders the shards wrote (or one holding them all)")->required();
  merge->add_option("--out", *merged, "Folder of the report")->required();
  merge->callback([dirs, merged] {
    mergeBench(*dirs, *merged);
    std::cout << "merged " << dirs->size() << " folder(s) -> " << *merged << "/report.json\n";
  });

  cmd->callback([merge, job, shard] {
    if (merge->parsed()) return;
    if (job->config.empty() || job->out.empty()) throw CLI::ValidationError("bench", "give --config and --out");
    if (shard->empty()) {
      job->shard = shardFromEnvironment();
    } else {
      std::tie(job->shard.index, job->shard.count) = shardArgument(*shard);
    }
    const int ran = runBenchJob(*job);
    std::cout << "ran " << ran << " episode(s)"
              << (job->shard.count > 1 ? " of shard " + std::to_string(job->shard.index) + "/" + std::to_string(job->shard.count) +
                                             " -> " + job->out + " (bench merge for the report)"
                                       : " -> " + job->out + "/report.json")
              << "\n";
  });
}

}  // namespace pilepick::cli
