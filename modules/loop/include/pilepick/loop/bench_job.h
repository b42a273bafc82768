#pragma once
/// \file
/// \brief `pilepick bench`: many closed-loop episodes on generated piles, every policy and
/// segmenter of the config on the same piles and seeds, sharded, resumable, merged into
/// one report.
#include <string>
#include <vector>

#include "pilepick/config/bench_config.h"
#include "pilepick/loop/episode.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"

namespace pilepick {

/// \brief Which part of a bench this process runs: piles i with i % count == index.
struct BenchShard {
  int index = 0;
  int count = 1;
};

/// \brief The shard a launcher gave this process, read from its environment: a Slurm array
/// task (SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT) or an Open MPI rank
/// (OMPI_COMM_WORLD_RANK, OMPI_COMM_WORLD_SIZE); the whole bench when neither is set.
BenchShard shardFromEnvironment();

/// \brief What to run and where.
struct BenchJob {
  std::string config;           ///< configs/bench/NAME.yaml
  std::string out;              ///< output folder
  int threads = 0;              ///< piles run in parallel; 0: all cores
  BenchShard shard;
  bool resume = false;          ///< go on with the episodes a killed run left in `out`
  EpisodeSettings settings;     ///< the files episodes use; policy, segmenter and step limit come from the config
};

/// \brief One pile of a bench as its episodes start from it: the dropped pile, its target,
/// whether no pixel of the target is seen at the start, and the episodes' seed.
struct BenchPile {
  Scene scene;
  std::string target;
  bool hidden_at_start = false;
  std::uint64_t seed = 0;
};

/// \brief Pile `index` of the bench `cfg` (as loadBenchConfig read it).
BenchPile benchPile(const BenchConfig& cfg, const Catalog& catalog, int index);

/// \brief Runs this shard's episodes, appending one JSON line per episode to
/// episodes.jsonl (episodes-K-of-N.jsonl for a shard; stage times apart in times*.jsonl),
/// and writes bench.json (what the bench is). An unsharded run then writes the report
/// (report.json, report.md, report.html). Returns the episodes run now. Throws InputError on
/// a bad config or shard, or a folder that holds another bench, or one that holds this
/// one without `resume`.
int runBenchJob(const BenchJob& job);

/// \brief Merges the episodes of `dirs` (one folder of each shard, or one folder holding
/// them all) into the report in `out`: the same bytes as one unsharded run. Throws
/// InputError when the shards are of different benches, overlap, or miss episodes.
void mergeBench(const std::vector<std::string>& dirs, const std::string& out);

}  // namespace pilepick
