#include "pilepick/loop/bench_job.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>
#include <tuple>

#include "bench_report.h"
#include "pilepick/config/bench_config.h"
#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"
#include "pilepick/core/parallel.h"
#include "pilepick/core/progress.h"
#include "pilepick/core/random.h"
#include "pilepick/physics/pile_simulator.h"
#include "pilepick/pipeline/generated_pile.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/sensor/depth_camera.h"

namespace pilepick {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;
using bench_detail::EpisodeLine;
using bench_detail::TimesLine;

using Key = std::tuple<int, std::string, std::string>;  // pile, segmenter, policy

int envInt(const char* name) {
  const char* v = std::getenv(name);
  if (!v || !*v) return -1;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  if (*end || n < 0 || n > 1000000) throw InputError(name, "", std::string("\"") + v + "\" is not a count");
  return static_cast<int>(n);
}

ordered_json benchJson(const BenchConfig& c) {
  return {{"name", c.name},       {"piles", c.piles},
          {"objects", c.objects}, {"classes", c.classes},
          {"seed", c.seed},       {"hidden_target_share", c.hidden_target_share},
          {"step_limit", c.step_limit}, {"policies", c.policies},
          {"segmenters", c.segmenters}};
}

std::string suffix(const BenchShard& s) {
  return s.count == 1 ? "" : "-" + std::to_string(s.index) + "-of-" + std::to_string(s.count);
}

// The complete lines of a JSON-lines file; a last line a kill cut short is dropped, and the
// file is cut back to the lines kept, so that appending goes on from there.
std::vector<json> readLines(const fs::path& file, bool truncate) {
  std::vector<json> lines;
  std::ifstream in(file, std::ios::binary);
  if (!in) return lines;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t pos = 0, kept = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;
    try {
      lines.push_back(json::parse(text.substr(pos, end - pos)));
    } catch (const json::exception&) {
      break;
    }
    pos = end + 1;
    kept = pos;
  }
  if (truncate && kept < text.size()) fs::resize_file(file, kept);
  return lines;
}

// One whole line per write, flushed: a kill leaves at most a partial last line.
class LineWriter {
public:
  explicit LineWriter(const fs::path& file) : file_(file.string()), out_(file, std::ios::binary | std::ios::app) {
    if (!out_) throw InputError(file_, "", "cannot be written");
  }
  void write(const std::string& line) {
    const std::lock_guard<std::mutex> lock(mutex_);
    errno = 0;
    out_ << line << '\n';
    out_.flush();
    if (!out_) throw InputError(file_, "", std::string("cannot write an episode's line (") + (errno ? std::strerror(errno) : "write failed") + ")");
  }

private:
  std::string file_;
  std::mutex mutex_;
  std::ofstream out_;
};

ordered_json readBenchJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "", "missing: not a bench folder");
  try {
    return ordered_json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(file.string(), "", std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace

BenchShard shardFromEnvironment() {
  BenchShard s;
  const int slurm_id = envInt("SLURM_ARRAY_TASK_ID"), slurm_count = envInt("SLURM_ARRAY_TASK_COUNT");
  const int rank = envInt("OMPI_COMM_WORLD_RANK"), size = envInt("OMPI_COMM_WORLD_SIZE");
  if (slurm_id >= 0 && slurm_count > 0) s = {slurm_id % slurm_count, slurm_count};
  else if (rank >= 0 && size > 0) s = {rank, size};
  return s;
}

namespace {

// Bounding-box volume per class name (0 for a class without a mesh).
std::map<std::string, double> classVolumes(const Catalog& catalog) {
  const std::map<int, Eigen::Vector3d> sizes = catalog.sizes();
  std::map<std::string, double> out;
  for (const ObjectClass& c : catalog.classes()) {
    const auto it = sizes.find(c.id);
    out[c.name] = it == sizes.end() ? 0.0 : it->second.prod();
  }
  return out;
}

}  // namespace

BenchPile benchPile(const BenchConfig& cfg, const Catalog& catalog, int index) {
  if (index < 0 || index >= cfg.piles)
    throw InputError("--pile", "", std::to_string(index) + " is not a pile of " + cfg.name + " (0.." + std::to_string(cfg.piles - 1) + ")");
  const PileRecipe recipe{cfg.seed, cfg.classes, cfg.objects, 0, 0.0, cfg.noise, cfg.arrangements};
  BenchPile pile;
  pile.seed = seedFor(cfg.seed, static_cast<std::uint64_t>(index));
  pile.scene = droppedPile(recipe, catalog, index);
  Frame first = renderScene(pile.scene, catalog);
  Rng rng(seedFor(pile.seed, 0x41dd));
  if (rng.uniform() < cfg.hidden_target_share) {
    // A pile that starts with its target out of sight: this one when a class of it is
    // unseen; else dropped again, the smallest class first so that the rest falls on it,
    // until no pixel of that class is seen.
    std::vector<std::string> unseen = unseenClasses(pile.scene, first);
    std::vector<std::string> classes = drawClasses(cfg.classes, cfg.objects, pile.seed);
    const std::map<std::string, double> volume = classVolumes(catalog);
    std::stable_sort(classes.begin(), classes.end(),
                     [&](const std::string& a, const std::string& b) { return volume.at(a) < volume.at(b); });
    for (int attempt = 1; unseen.empty() && attempt <= 8; ++attempt) {
      Scene again = pile.scene;
      again.objects = dropPile(again.bin, catalog, classes, seedFor(pile.seed, 0x41dd + static_cast<std::uint64_t>(attempt))).objects;
      const Frame look = renderScene(again, catalog);
      const std::vector<std::string> hidden = unseenClasses(again, look);
      if (std::find(hidden.begin(), hidden.end(), classes.front()) == hidden.end()) continue;
      pile.scene = std::move(again);
      first = look;
      unseen = {classes.front()};
    }
    if (!unseen.empty()) {
      pile.target = unseen[rng.below(unseen.size())];
      pile.hidden_at_start = true;
      return pile;
    }
  }
  pile.target = pileTarget(pile.scene, first, recipe, index);
  pile.hidden_at_start = false;
  for (const std::string& c : unseenClasses(pile.scene, first)) pile.hidden_at_start = pile.hidden_at_start || c == pile.target;
  return pile;
}

int runBenchJob(const BenchJob& job) {
  if (job.shard.count < 1 || job.shard.index < 0 || job.shard.index >= job.shard.count)
    throw InputError("--shard", "", std::to_string(job.shard.index) + "/" + std::to_string(job.shard.count) +
                                        ": K/N needs 0 <= K < N");
  const Catalog catalog = Catalog::load(job.settings.catalog);
  const BenchConfig cfg = loadBenchConfig(job.config, catalog.classNames(), policyNames(), {"oracle", "net"});
  const ordered_json bench = benchJson(cfg);
  const fs::path out = job.out;
  fs::create_directories(out);
  const fs::path bench_file = out / "bench.json";
  const fs::path episodes_file = out / ("episodes" + suffix(job.shard) + ".jsonl");
  const fs::path times_file = out / ("times" + suffix(job.shard) + ".jsonl");
  if (fs::exists(bench_file)) {
    if (readBenchJson(bench_file) != bench)
      throw InputError(bench_file.string(), "", "holds another bench than " + job.config + ": use another folder");
  }
  if (fs::exists(episodes_file) && !job.resume)
    throw InputError(episodes_file.string(), "", "holds episodes already: --resume to go on with them");
  if (!fs::exists(bench_file)) writeFileAtomically(bench_file, bench.dump(2) + "\n");

  // What a killed run finished stays; its partial last line goes.
  std::set<Key> done;
  for (const json& j : readLines(episodes_file, true)) {
    const EpisodeLine e = bench_detail::decodeEpisode(j);
    done.insert({e.pile, e.segmenter, e.policy});
  }
  readLines(times_file, true);

  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int workers = job.threads > 0 ? job.threads : cores;
  // One runner per (segmenter, policy): models and judges loaded once.
  std::map<std::pair<std::string, std::string>, std::unique_ptr<EpisodeRunner>> runners;
  for (const std::string& segmenter : cfg.segmenters)
    for (const std::string& policy : cfg.policies) {
      EpisodeSettings s = job.settings;
      // The cores left to each of the piles run at once go to its steps.
      s.threads = std::max(1, cores / workers);
      s.segmenter = segmenter;
      s.policy = policy;
      s.step_limit = cfg.step_limit;
      runners[{segmenter, policy}] = std::make_unique<EpisodeRunner>(s);
    }
  std::vector<int> piles;
  for (int i = job.shard.index; i < cfg.piles; i += job.shard.count) {
    bool all = true;
    for (const std::string& segmenter : cfg.segmenters)
      for (const std::string& policy : cfg.policies) all = all && done.count({i, segmenter, policy});
    if (!all) piles.push_back(i);
  }
  LineWriter episodes(episodes_file), times(times_file);
  Progress progress("piles", piles.size(), piles.size() < 3);
  std::mutex count_mutex;
  int ran = 0;
  forEachIndex(piles.size(), job.threads, [&](std::size_t k) {
    const int i = piles[k];
    const BenchPile pile = benchPile(cfg, catalog, i);
    for (const std::string& segmenter : cfg.segmenters)
      for (const std::string& policy : cfg.policies) {
        if (done.count({i, segmenter, policy})) continue;
        const EpisodeRecord r = runners.at({segmenter, policy})->run(pile.scene, pile.target, pile.seed);
        EpisodeLine e;
        e.pile = i;
        e.segmenter = segmenter;
        e.policy = policy;
        e.target = pile.target;
        e.hidden_at_start = pile.hidden_at_start;
        e.success = r.success;
        e.end = r.end;
        e.actions = r.actions;
        e.sweeps = r.sweeps;
        e.wrong_picks = r.wrong_picks;
        e.disturbed = r.disturbed;
        e.fell_out = r.fell_out;
        e.planning_failures = r.planning_failures;
        e.grasps_failed = r.grasps_failed_on_true_shape;
        e.steps = static_cast<int>(r.steps.size());
        if (!r.steps.empty()) e.last_step = stepSummary(r.steps.back());
        TimesLine t{i, segmenter, policy, {}};
        for (const EpisodeStep& s : r.steps) {
          t.stages["render"].push_back(s.times.render);
          t.stages["segment"].push_back(s.times.segment);
          t.stages["perceive"].push_back(s.times.perceive);
          t.stages["decide"].push_back(s.times.decide);
          t.stages["plan"].push_back(s.times.plan);
          t.stages["execute"].push_back(s.times.execute);
        }
        // Times first: an episode line without its times would be counted and never timed.
        times.write(bench_detail::encode(t).dump());
        episodes.write(bench_detail::encode(e).dump());
        const std::lock_guard<std::mutex> lock(count_mutex);
        ++ran;
      }
    progress.tick();
  });
  progress.finish();
  if (job.shard.count == 1) mergeBench({job.out}, job.out);
  return ran;
}

void mergeBench(const std::vector<std::string>& dirs, const std::string& out) {
  if (dirs.empty()) throw InputError("bench merge", "", "no folder to merge");
  std::optional<ordered_json> bench;
  std::map<Key, EpisodeLine> episodes;
  std::map<Key, TimesLine> times;
  for (const std::string& dir : dirs) {
    const fs::path bench_file = fs::path(dir) / "bench.json";
    const ordered_json b = readBenchJson(bench_file);
    if (bench && b != *bench) throw InputError(bench_file.string(), "", "is another bench than " + dirs.front() + "'s");
    bench = b;
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      const bool is_episodes = name.rfind("episodes", 0) == 0, is_times = name.rfind("times", 0) == 0;
      if (entry.path().extension() != ".jsonl" || (!is_episodes && !is_times)) continue;
      for (const json& j : readLines(entry.path(), false)) {
        try {
          if (is_episodes) {
            const EpisodeLine e = bench_detail::decodeEpisode(j);
            if (!episodes.emplace(Key{e.pile, e.segmenter, e.policy}, e).second)
              throw InputError(entry.path().string(), "pile", "episode of pile " + std::to_string(e.pile) + ", " +
                                                                  e.segmenter + ", " + e.policy + " found twice: shards overlap");
          } else {
            const TimesLine t = bench_detail::decodeTimes(j);
            times.emplace(Key{t.pile, t.segmenter, t.policy}, t);
          }
        } catch (const json::exception& ex) {
          throw InputError(entry.path().string(), "", std::string("not an episode line: ") + ex.what());
        }
      }
    }
  }
  const int piles = bench->at("piles").get<int>();
  std::size_t missing = 0;
  for (int i = 0; i < piles; ++i)
    for (const auto& segmenter : bench->at("segmenters"))
      for (const auto& policy : bench->at("policies"))
        missing += !episodes.count({i, segmenter.get<std::string>(), policy.get<std::string>()});
  if (missing)
    throw InputError(dirs.front(), "episodes", std::to_string(missing) + " episodes missing: a shard has not finished");
  std::vector<EpisodeLine> all;
  for (auto& [key, e] : episodes) all.push_back(e);
  std::vector<TimesLine> all_times;
  for (auto& [key, t] : times) all_times.push_back(t);
  fs::create_directories(out);
  if (!fs::exists(fs::path(out) / "bench.json")) writeFileAtomically(fs::path(out) / "bench.json", bench->dump(2) + "\n");
  bench_detail::writeReport(out, *bench, std::move(all), all_times);
}

}  // namespace pilepick
