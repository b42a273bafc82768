// PILEPICK_DATA_DIR moves the folder pilepick's own files are read from (catalog, gripper,
// models, judges): every command honours it, not only those that take a --catalog.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "run_cli.h"

using namespace pilepick::testing;
namespace fs = std::filesystem;

namespace {

// Sets PILEPICK_DATA_DIR for the commands this test runs, and puts the old value back.
class DataFolder {
public:
  explicit DataFolder(const fs::path& dir) {
    const char* old = std::getenv("PILEPICK_DATA_DIR");
    if (old) old_ = old;
    setenv("PILEPICK_DATA_DIR", dir.c_str(), 1);
  }
  ~DataFolder() { setenv("PILEPICK_DATA_DIR", old_.c_str(), 1); }

private:
  std::string old_;
};

// A data folder with copies of the built-in catalog, gripper and oracle's judge.
void copyDataFiles(const TempDir& data) {
  for (const char* file : {"configs/catalog.yaml", "configs/gripper.yaml", "datasets/models/blocking-oracle.json"}) {
    fs::create_directories((data.path() / file).parent_path());
    fs::copy_file(sourcePath(file), data.path() / file);
  }
}

}  // namespace

TEST(DataFolderCli, DecideAndEvalDecisionsReadTheGripperOfTheDataFolder) {
  const TempDir dir, data;
  const DataFolder folder(data.path());
  const std::string scene = sourcePath("datasets/scenes/demo.yaml");
  const std::string config = dir.write("e.yaml", "name: e\npiles: 1\nobjects: 4\nseed: 5\nsegmenters: [oracle]\n");

  // The data folder's own gripper works: whatever goes wrong below is the gripper's doing.
  copyDataFiles(data);
  CliResult r = runPilepick("decide " + scene + " --target bowl --out " + (dir.path() / "d").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // Millimetres where metres belong: refused, naming the data folder's file.
  data.write("configs/gripper.yaml", "max_opening: 80\n");
  const std::string expected = (data.path() / "configs/gripper.yaml").string() + ": max_opening: must be > 0";
  for (const std::string& command : {"decide " + scene + " --target bowl", "eval-decisions --config " + config}) {
    SCOPED_TRACE(command);
    const fs::path out = dir.path() / "bad";
    r = runPilepick(command + " --out " + out.string(), dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.substr(0, expected.size()), expected);
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}
