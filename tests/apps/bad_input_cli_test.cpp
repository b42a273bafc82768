// Every kind of bad scene or catalog: exit code 2, one line naming file, field and
// problem, and no output folder left behind.
#include <filesystem>

#include <gtest/gtest.h>

#include "run_cli.h"

using namespace pilepick::testing;
namespace fs = std::filesystem;

namespace {

const char* kCamera = "camera: {width: 64, height: 48, fx: 60, fy: 60}\n";
const char* kCan = "  - class: soda_can\n    pose: {position: [0, 0, 0.061], quaternion: [1, 0, 0, 0]}\n";

struct Case {
  const char* name;
  std::string scene;
  std::string message;  // after "<dir>/"
};

void expectRejected(const TempDir& dir, const std::string& args, const std::string& message) {
  const fs::path out = dir.path() / "out";
  const CliResult r = runPilepick(args + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  const std::string prefix = dir.path().string() + "/";
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_EQ(r.err.substr(0, prefix.size()), prefix);
  EXPECT_EQ(r.err.substr(prefix.size(), message.size()), message);
  EXPECT_FALSE(fs::exists(out)) << "output left behind";
}

}  // namespace

TEST(BadInputCli, ScenesAreRejectedWithOneLineAndNoOutput) {
  const std::vector<Case> cases = {
      {"unknown key", std::string(kCamera) + "objcts: []\nobjects:\n" + kCan, "demo.yaml: objcts: unknown key"},
      {"unknown class", std::string(kCamera) + "objects:\n" + kCan + kCan + kCan +
                            "  - class: cann\n    pose: {position: [0, 0, 0.1]}\n",
       "demo.yaml: objects[3].class: unknown class 'cann'"},
      {"rotation", std::string(kCamera) + "objects:\n  - class: soda_can\n    pose: {position: [0, 0, 0.061], quaternion: [0, 0, 0, 0]}\n",
       "demo.yaml: objects[0].pose.quaternion: rotation cannot be normalised"},
      {"outside", std::string(kCamera) + "objects:\n  - class: soda_can\n    pose: {position: [0, 0.3, 0.061]}\n",
       "demo.yaml: objects[0]: object outside the bin"},
      {"fx", "camera: {fx: 0}\nobjects:\n" + std::string(kCan), "demo.yaml: camera.fx: must be positive"},
      {"zero size", "camera: {width: 0}\nobjects:\n" + std::string(kCan), "demo.yaml: camera.width: image size must be in 1..8192"},
      {"huge size", "camera: {height: 1000000}\nobjects:\n" + std::string(kCan), "demo.yaml: camera.height: image size must be in 1..8192"},
      {"truncated", std::string(kCamera) + "objects:\n  - class: soda_can\n    pose: {position: [0, 0,", "demo.yaml: line "},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    TempDir dir;
    expectRejected(dir, "render " + dir.write("demo.yaml", c.scene), c.message);
  }
}

TEST(BadInputCli, MissingSceneFile) {
  TempDir dir;
  expectRejected(dir, "render " + (dir.path() / "nothere.yaml").string(),
                 "nothere.yaml: cannot open file (No such file or directory)");
}

TEST(BadInputCli, CorruptMeshInTheCatalog) {
  TempDir dir;
  dir.write("broken.stl", std::string(80, ' ') + std::string("\x10\x00\x00\x00", 4) + std::string(30, 'x'));
  const std::string catalog = dir.write("catalog.yaml", "classes:\n  - {name: part, id: 1, mesh: broken.stl}\n");
  const std::string scene = dir.write("demo.yaml", "objects:\n  - class: part\n    pose: {position: [0, 0, 0.05]}\n");
  expectRejected(dir, "render " + scene + " --catalog " + catalog,
                 "broken.stl: triangles: file truncated: header says 16 triangles");
}
