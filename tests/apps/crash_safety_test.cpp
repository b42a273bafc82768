// Long runs as they fail in real use: dataset generation, training, eval-decisions and bench,
// each killed with SIGKILL at three random moments and resumed, end with the bytes of an
// uninterrupted run; a full disk or a read-only output folder gives one clear line, exit
// code 2, and no half-written file.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pilepick/core/random.h"
#include "pilepick/viz/png.h"
#include "read_back.h"
#include "run_cli.h"

using namespace pilepick;
using namespace pilepick::testing;
namespace fs = std::filesystem;

namespace {

bool endsWith(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// Every finished file under `root` with its bytes: a killed writer's temporary (.tmp-PID)
// is never taken for a finished file, and logs, which say when things ran, are left out.
std::map<std::string, std::string> finished(const fs::path& root) {
  std::map<std::string, std::string> files;
  if (!fs::exists(root)) return files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string name = fs::relative(e.path(), root).string();
    if (!e.is_regular_file() || name.find(".tmp-") != std::string::npos || endsWith(name, ".log"))
      continue;
    files[name] = readAll(e.path());
  }
  return files;
}

// Runs `args` to its end; how long it took.
double timedRun(const std::string& args, const TempDir& dir) {
  const auto t0 = std::chrono::steady_clock::now();
  const CliResult r = runPilepick(args, dir);
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Starts `args` and kills it with SIGKILL after `seconds`: whether it was still running then.
bool killedAfter(const std::string& args, double seconds, const TempDir& dir) {
  const fs::path status = dir.path() / "status";
  const std::string cmd = "(" + std::string(PILEPICK_EXE) + " " + args + " > /dev/null 2>&1 & pid=$!; sleep " +
                          std::to_string(seconds) + "; kill -9 $pid 2> /dev/null; wait $pid; echo $? > " + status.string() + ")";
  std::system(cmd.c_str());
  return std::stoi(readAll(status)) == 128 + 9;
}

// `first` (then `first` + " --resume") killed at three moments drawn with `seed`, each a
// twelfth to a quarter of an uninterrupted run's `seconds` (so all three come before its
// end), then resumed to the end.
void killThreeTimesThenResume(const std::string& first, double seconds, std::uint64_t seed, const TempDir& dir) {
  Rng rng(seed);
  for (int kill = 0; kill < 3; ++kill) {
    const double moment = rng.uniform(1.0 / 12, 0.25) * seconds;
    EXPECT_TRUE(killedAfter(first + (kill ? " --resume" : ""), moment, dir)) << "kill " << kill << " at " << moment << " s came after the end";
  }
  const CliResult r = runPilepick(first + " --resume", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

void expectSameFiles(const std::map<std::string, std::string>& after, const std::map<std::string, std::string>& reference) {
  EXPECT_EQ(after.size(), reference.size());
  for (const auto& [name, bytes] : reference) {
    const auto it = after.find(name);
    ASSERT_NE(it, after.end()) << name << " is missing after the resumes";
    EXPECT_TRUE(it->second == bytes) << name << " differs from the uninterrupted run's";
  }
}

const char* kDatasetConfig = "name: small\nsplit: train\npiles: 8\nobjects: 5\nseed: 11\nnoise: {enabled: true}\n";

// A tmpfs of `size` at `where` (root only; `options` e.g. "ro"), unmounted at the end.
class Mount {
public:
  Mount(const fs::path& where, const std::string& options) : where_(where) {
    fs::create_directories(where);
    mounted_ = std::system(("mount -t tmpfs -o " + options + " tmpfs " + where.string() + " 2> /dev/null").c_str()) == 0;
  }
  ~Mount() {
    if (mounted_) std::system(("umount " + where_.string()).c_str());
  }
  bool mounted() const { return mounted_; }
  bool remount(const std::string& options) const {
    return std::system(("mount -o remount," + options + " " + where_.string()).c_str()) == 0;
  }

private:
  fs::path where_;
  bool mounted_ = false;
};

// One line, the problem named.
void expectOneLineNaming(const CliResult& r, const std::string& words) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace

TEST(CrashSafety, DatasetGenerationKilledThreeTimesEndsWithTheSameBytes) {
  const TempDir dir;
  const std::string config = dir.write("small.yaml", kDatasetConfig);
  const fs::path ref = dir.path() / "ref", out = dir.path() / "killed";
  const double seconds = timedRun("dataset generate --quiet --config " + config + " --out " + ref.string(), dir);
  const auto reference = finished(ref);
  ASSERT_GT(reference.size(), 8u * 14);
  killThreeTimesThenResume("dataset generate --quiet --config " + config + " --out " + out.string(), seconds, 101, dir);
  expectSameFiles(finished(out), reference);
}

TEST(CrashSafety, TrainingKilledThreeTimesEndsWithTheSameModel) {
  const TempDir dir;
  ASSERT_EQ(runPilepick("dataset generate --quiet --config " + sourcePath("configs/datagen/smoke.yaml") + " --out " +
                            (dir.path() / "data").string(), dir).exit_code, 0);
  // Small and many epochs: a checkpoint every few tenths of a second.
  auto config = [&](const std::string& name) {
    return dir.write(name + ".yaml", "name: " + name + "\ndataset: " + (dir.path() / "data/coco_train.json").string() +
                                         "\nannotation: full\ninput: rgbd\ninput_size: [64, 48]\nwidth: 8\nepochs: 60\n"
                                         "batch: 2\nlearning_rate: 0.002\nseed: 1\nmodel: " + (dir.path() / name / "m.pt").string() + "\n");
  };
  const std::string ref = config("ref"), killed = config("killed");
  const double seconds = timedRun("train --threads 1 --config " + ref, dir);
  // The model; the checkpoint beside it is the run's own state (the optimizer's, as it
  // serializes itself after a reload), whose bytes are not the product.
  const std::map<std::string, std::string> reference{{"m.pt", readAll(dir.path() / "ref/m.pt")}};
  killThreeTimesThenResume("train --threads 1 --config " + killed, seconds, 202, dir);
  expectSameFiles({{"m.pt", readAll(dir.path() / "killed/m.pt")}}, reference);
}

TEST(CrashSafety, EvalDecisionsKilledThreeTimesEndsWithTheSameRecords) {
  const TempDir dir;
  const std::string args = "eval-decisions --scenes --config " + sourcePath("configs/eval/smoke.yaml") + " --out ";
  const fs::path ref = dir.path() / "ref", out = dir.path() / "killed";
  const double seconds = timedRun(args + ref.string(), dir);
  const auto reference = finished(ref);
  ASSERT_EQ(reference.size(), 3u + 4);  // the report, its table, the records and the four piles
  killThreeTimesThenResume(args + out.string(), seconds, 303, dir);
  expectSameFiles(finished(out), reference);
  EXPECT_FALSE(fs::exists(out / "partial"));
}

TEST(CrashSafety, BenchKilledThreeTimesEndsWithTheSameReport) {
  const TempDir dir;
  const std::string args = "bench --config " + sourcePath("configs/bench/smoke.yaml") + " --out ";
  const fs::path ref = dir.path() / "ref", out = dir.path() / "killed";
  const double seconds = timedRun(args + ref.string(), dir);
  // The report's numbers; the episodes' lines and the HTML page also say how long stages took.
  std::map<std::string, std::string> reference;
  for (const char* f : {"report.json", "report.md"}) reference[f] = readAll(ref / f);
  killThreeTimesThenResume(args + out.string(), seconds, 404, dir);
  std::map<std::string, std::string> after;
  for (const auto& [name, bytes] : reference) after[name] = readAll(out / name);
  expectSameFiles(after, reference);
}

TEST(CrashSafety, AFullDiskGivesOneLineAndNothingHalfWrittenThenResumes) {
  const TempDir dir;
  const Mount disk(dir.path() / "disk", "size=600k");
  if (!disk.mounted()) GTEST_SKIP() << "mounting a small tmpfs needs root";
  const std::string args = "dataset generate --quiet --config " + sourcePath("configs/datagen/smoke.yaml") + " --out ";
  const fs::path ref = dir.path() / "ref", out = dir.path() / "disk" / "data";
  timedRun(args + ref.string(), dir);
  const CliResult r = runPilepick(args + out.string(), dir);
  expectOneLineNaming(r, "No space left on device");
  EXPECT_FALSE(fs::exists(out / "coco_train.json")) << "an unfinished dataset must not look finished";
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (!e.is_regular_file()) continue;
    ++files;
    const std::string name = e.path().string();
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name << " was left behind";
    if (endsWith(name, ".png") && name.find("/depth/") != std::string::npos) EXPECT_NO_THROW(readPng16(name)) << name;
    else if (endsWith(name, ".png")) EXPECT_NO_THROW(readPng(name)) << name;
    if (endsWith(name, ".json")) EXPECT_NO_THROW((void)nlohmann::json::parse(readAll(e.path()))) << name;
  }
  EXPECT_GT(files, 0u) << "the disk filled before anything was written: nothing was tested";
  // Room made, the run goes on to the bytes it would have had.
  ASSERT_TRUE(disk.remount("size=64m"));
  ASSERT_EQ(runPilepick(args + out.string() + " --resume", dir).exit_code, 0);
  EXPECT_EQ(finished(out), finished(ref));
}

TEST(CrashSafety, AReadOnlyOutputFolderGivesOneLine) {
  const TempDir dir;
  const Mount disk(dir.path() / "ro", "ro,size=1m");
  if (!disk.mounted()) GTEST_SKIP() << "mounting a read-only tmpfs needs root";
  const fs::path out = dir.path() / "ro" / "out";
  expectOneLineNaming(runPilepick("dataset generate --quiet --config " + sourcePath("configs/datagen/smoke.yaml") + " --out " +
                                      out.string(), dir),
                      "Read-only file system");
  expectOneLineNaming(runPilepick("eval-decisions --config " + sourcePath("configs/eval/smoke.yaml") + " --out " + out.string(), dir),
                      "Read-only file system");
  expectOneLineNaming(runPilepick("bench --config " + sourcePath("configs/bench/smoke.yaml") + " --out " + out.string(), dir),
                      "Read-only file system");
}
