// pilepick bench as a user runs it: the smoke bench's report, the same report after a kill
// and a resume, from two shards (by hand and under mpirun) merged, and bad input refused.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "read_back.h"
#include "run_cli.h"

using namespace pilepick::testing;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string kSmoke = sourcePath("configs/bench/smoke.yaml");

// The smoke bench run once, uninterrupted: what every other run must give.
struct Reference {
  TempDir dir;
  fs::path out = dir.path() / "bench";
  Reference() {
    const CliResult r = runPilepick("bench --config " + kSmoke + " --out " + out.string(), dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
};

const Reference& reference() {
  static const Reference r;
  return r;
}

std::size_t lines(const fs::path& file) {
  const std::string text = readAll(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(BenchCli, TheSmokeBenchReportsEveryPolicyOnTheSamePiles) {
  const Reference& ref = reference();
  const json report = load(ref.out / "report.json");
  ASSERT_EQ(report["runs"].size(), 2u);
  EXPECT_EQ(report["runs"][0]["policy"], "pilepick");
  EXPECT_EQ(report["runs"][1]["policy"], "largest-first");
  for (const json& run : report["runs"]) {
    EXPECT_EQ(run["episodes"], 3);
    EXPECT_EQ(run["success_within"].size(), 4u);
    EXPECT_EQ(run["actions"].size(), 5u);
    EXPECT_GE(run["success"].get<double>(), 0.0);
  }
  EXPECT_EQ(lines(ref.out / "episodes.jsonl"), 6u);
  EXPECT_EQ(lines(ref.out / "times.jsonl"), 6u);
  const std::string md = readAll(ref.out / "report.md");
  EXPECT_NE(md.find("| pilepick | oracle | 3 |"), std::string::npos) << md;
  const std::string page = readAll(ref.out / "report.html");
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_NE(page.find("largest-first, oracle masks"), std::string::npos);
  EXPECT_TRUE(fs::exists(ref.out / "times.json"));
}

TEST(BenchCli, AnEpisodeReplaysABenchPileAsTheBenchRanIt) {
  const Reference& ref = reference();
  std::istringstream in(readAll(ref.out / "episodes.jsonl"));
  std::string line;
  int replayed = 0;
  while (std::getline(in, line)) {
    const json e = json::parse(line);
    if (e["pile"] != 2 || e["policy"] != "pilepick") continue;
    const fs::path out = ref.dir.path() / "replay";
    const CliResult r = runPilepick("episode --bench " + kSmoke + " --pile 2 --policy pilepick --segmenter oracle --out " + out.string(),
                                    ref.dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json ep = load(out / "episode.json");
    EXPECT_EQ(ep["target"], e["target"]);
    EXPECT_EQ(ep["success"], e["success"]);
    EXPECT_EQ(ep["end"], e["end"]);
    EXPECT_EQ(ep["actions"], e["actions"]);
    EXPECT_EQ(ep["disturbed"], e["disturbed"]);
    EXPECT_EQ(ep["steps"].size(), e["steps"].get<std::size_t>());
    ++replayed;
  }
  EXPECT_EQ(replayed, 1);
  const TempDir dir;
  for (const auto& [args, words] : std::vector<std::pair<std::string, std::string>>{
           {"--bench " + kSmoke, "--pile"}, {"--bench " + kSmoke + " --pile 3", "not a pile"}}) {
    const CliResult r = runPilepick("episode " + args + " --out " + (dir.path() / "x").string(), dir);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir.path() / "x"));
  }
}

TEST(BenchCli, AKilledBenchResumedGivesTheReportOfAnUninterruptedOne) {
  const Reference& ref = reference();
  const TempDir dir;
  const fs::path out = dir.path() / "bench";
  // Killed for real once its first episode is written...
  const fs::path lines_file = out / "episodes.jsonl";
  const std::string cmd = "(" + std::string(PILEPICK_EXE) + " bench --config " + kSmoke + " --threads 1 --out " +
                          out.string() + " > /dev/null 2>&1 & pid=$!; while [ ! -s " + lines_file.string() +
                          " ] && kill -0 $pid 2> /dev/null; do sleep 0.02; done; kill -9 $pid 2> /dev/null; wait $pid)";
  std::system(cmd.c_str());
  EXPECT_LT(lines(lines_file), 6u) << "the kill came too late to test anything";
  ASSERT_TRUE(fs::exists(out / "bench.json"));
  // ... and as if in the middle of writing a line.
  std::ofstream(out / "episodes.jsonl", std::ios::app) << "{\"pile\": 2, \"segm";
  const CliResult r = runPilepick("bench --config " + kSmoke + " --resume --out " + out.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readAll(out / "report.json"), readAll(ref.out / "report.json"));
  EXPECT_EQ(readAll(out / "report.md"), readAll(ref.out / "report.md"));
  EXPECT_EQ(lines(out / "episodes.jsonl"), 6u);
}

TEST(BenchCli, TwoShardsMergedGiveTheReportOfOneRun) {
  const Reference& ref = reference();
  const TempDir dir;
  const fs::path a = dir.path() / "a", b = dir.path() / "b", merged = dir.path() / "merged";
  ASSERT_EQ(runPilepick("bench --config " + kSmoke + " --shard 0/2 --out " + a.string(), dir).exit_code, 0);
  // Not whole yet: merging one shard says what is missing.
  const CliResult early = runPilepick("bench merge " + a.string() + " --out " + merged.string(), dir);
  EXPECT_EQ(early.exit_code, 2);
  EXPECT_NE(early.err.find("episodes missing"), std::string::npos) << early.err;
  ASSERT_EQ(runPilepick("bench --config " + kSmoke + " --shard 1/2 --out " + b.string(), dir).exit_code, 0);
  const CliResult r = runPilepick("bench merge " + a.string() + " " + b.string() + " --out " + merged.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readAll(merged / "report.json"), readAll(ref.out / "report.json"));
  EXPECT_EQ(readAll(merged / "report.md"), readAll(ref.out / "report.md"));
}

TEST(BenchCli, MpiRanksShardTheBenchWithoutBeingTold) {
  ASSERT_EQ(std::system("command -v mpirun > /dev/null 2>&1"), 0) << "mpirun is not installed (tools/install-deps.sh --tests)";
  const Reference& ref = reference();
  const TempDir dir;
  const fs::path out = dir.path() / "bench", merged = dir.path() / "merged";
  const std::string cmd = "mpirun --allow-run-as-root --oversubscribe -n 2 " + std::string(PILEPICK_EXE) +
                          " bench --config " + kSmoke + " --threads 1 --out " + out.string() + " > " +
                          (dir.path() / "mpi.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << readAll(dir.path() / "mpi.log");
  EXPECT_TRUE(fs::exists(out / "episodes-0-of-2.jsonl"));
  EXPECT_TRUE(fs::exists(out / "episodes-1-of-2.jsonl"));
  const CliResult r = runPilepick("bench merge " + out.string() + " --out " + merged.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readAll(merged / "report.json"), readAll(ref.out / "report.json"));
}

TEST(BenchCli, BadInputIsRefusedInOneLine) {
  const TempDir dir;
  const auto refused = [&](const std::string& args, const std::string& words) {
    const CliResult r = runPilepick("bench " + args, dir);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  };
  const fs::path bad = dir.path() / "bad.yaml";
  std::ofstream(bad) << "name: bad\npolicies: [pilepick, greedy]\n";
  refused("--config " + bad.string() + " --out " + (dir.path() / "x").string(), "greedy");
  const fs::path loud = dir.path() / "loud.yaml";
  std::ofstream(loud) << "name: loud\nnoise: {axial_a: 3}\n";
  refused("--config " + loud.string() + " --out " + (dir.path() / "z").string(), "noise.axial_a");
  refused("--config " + kSmoke + " --shard 2/2 --out " + (dir.path() / "y").string(), "--shard");
  refused("--config " + kSmoke + " --out " + reference().out.string(), "--resume");
}

}  // namespace
