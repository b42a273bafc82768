// pilepick view as a user runs it: after perceive and plan, on every kind of input, and on
// bad input (one line, exit 2, nothing written).
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "pilepick/viz/png.h"
#include "read_back.h"
#include "run_cli.h"

using namespace pilepick::testing;
namespace fs = std::filesystem;

namespace {

const std::string kDemo = sourcePath("datasets/scenes/demo.yaml");

// The demo scene perceived (oracle masks: quick) and the bowl's grasp planned on it, once.
struct Perceived {
  TempDir dir;
  fs::path perception = dir.path() / "perceive";
  fs::path plan = dir.path() / "plan";
  Perceived() {
    EXPECT_EQ(runPilepick("perceive " + kDemo + " --out " + perception.string(), dir).exit_code, 0);
    EXPECT_EQ(runPilepick("plan --perception " + perception.string() + " --target bowl --out " + plan.string(), dir).exit_code, 0);
  }
};

const Perceived& perceived() {
  static const Perceived p;
  return p;
}

TEST(ViewCli, TheOctomapAndThePlanOfTheMainJobAreDrawn) {
  const Perceived& p = perceived();
  const TempDir dir;
  const fs::path png = dir.path() / "view.png", html = dir.path() / "view.html";
  const CliResult r = runPilepick("view " + (p.perception / "occupancy.ot").string() + " " + (p.plan / "plan.json").string() +
                                      " --out " + png.string() + " --html " + html.string(),
                                  dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const pilepick::Image<std::uint8_t> img = pilepick::readPng(png.string());
  EXPECT_EQ(img.width, 1280);
  EXPECT_EQ(img.height, 960);
  const std::string page = readAll(html);
  // Self-contained: no script, style or image is fetched from anywhere.
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("fetch("), std::string::npos);
  EXPECT_NE(page.find("\"name\":\"occupied\""), std::string::npos);
  EXPECT_NE(page.find("\"name\":\"path\""), std::string::npos);
  // The segments' names come from the segments.json beside the .ot.
  EXPECT_NE(page.find("segment 0: "), std::string::npos);
}

TEST(ViewCli, EveryKindOfInputIsDrawnAndTheSameInputGivesTheSameBytes) {
  const Perceived& p = perceived();
  const TempDir dir;
  const std::string inputs = (p.perception / "occupancy.bt").string() + " " + (p.perception / "cloud.pcd").string() +
                             " " + p.perception.string();
  const auto view = [&](const std::string& name, const std::string& extra) {
    const fs::path png = dir.path() / name;
    const CliResult r = runPilepick("view " + inputs + " --views top,iso --size 640x300 --unknown --out " + png.string() + extra, dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return readAll(png);
  };
  const std::string a = view("a.png", " --threads 1"), b = view("b.png", " --threads 2");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  const pilepick::Image<std::uint8_t> img = pilepick::readPng((dir.path() / "a.png").string());
  EXPECT_EQ(img.width, 640);
  EXPECT_EQ(img.height, 300);
  // A view from the perception's own camera is added with --camera.
  const CliResult r = runPilepick("view " + (p.perception / "occupancy.bt").string() + " --views top --camera " +
                                      (p.perception / "camera.yaml").string() + " --out " + (dir.path() / "c.png").string(),
                                  dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

void write(const fs::path& file, const std::string& bytes) { std::ofstream(file, std::ios::binary) << bytes; }

// One line naming the file, exit 2, and neither the picture nor the page written.
void expectRefused(const std::string& inputs, const std::string& words, const TempDir& dir) {
  const fs::path png = dir.path() / "refused.png", html = dir.path() / "refused.html";
  const CliResult r = runPilepick("view " + inputs + " --out " + png.string() + " --html " + html.string(), dir);
  EXPECT_EQ(r.exit_code, 2) << inputs << "\n" << r.err;
  EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(png));
  EXPECT_FALSE(fs::exists(html));
}

TEST(ViewCli, BadInputIsRefusedInOneLine) {
  const Perceived& p = perceived();
  const TempDir dir;
  write(dir.path() / "empty.bt", "");
  expectRefused((dir.path() / "empty.bt").string(), "empty.bt: empty file", dir);

  const std::string bt = readAll(p.perception / "occupancy.bt");
  write(dir.path() / "cut.bt", bt.substr(0, bt.size() / 2));
  expectRefused((dir.path() / "cut.bt").string(), "cut.bt: data: ends inside the tree", dir);

  // A tree with no node at all.
  write(dir.path() / "none.bt", "# Octomap OcTree binary file\nid OcTree\nsize 0\nres 0.01\ndata\n");
  expectRefused((dir.path() / "none.bt").string(), "none.bt: size: the tree is empty", dir);

  // A counting tree holds hit counts, not occupancy: nothing to colour it by.
  write(dir.path() / "counts.ot", std::string("# Octomap OcTree file\nid CountingOcTree\nsize 1\nres 0.01\ndata\n") +
                                      std::string("\x01\x00\x00\x00\x00", 5));
  expectRefused((dir.path() / "counts.ot").string(), "counts.ot: id: \"CountingOcTree\" is not a tree", dir);

  write(dir.path() / "nan.pcd",
        "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
        "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\nnan nan nan\nnan nan nan\n");
  expectRefused((dir.path() / "nan.pcd").string(), "nan.pcd: points: no finite point", dir);

  write(dir.path() / "notes.txt", "hello\n");
  expectRefused((dir.path() / "notes.txt").string(), "notes.txt: not an OctoMap", dir);

  // The same bin without its chips can: a plan made there does not belong over this map.
  std::string scene = readAll(kDemo);
  const std::size_t from = scene.find("  - class: chips_can"), to = scene.find("  - class: soda_can");
  ASSERT_NE(from, std::string::npos);
  scene.erase(from, to - from);
  write(dir.path() / "other.yaml", scene);
  const fs::path other = dir.path() / "other-plan";
  ASSERT_EQ(runPilepick("plan " + (dir.path() / "other.yaml").string() + " --target bowl --out " + other.string(), dir).exit_code, 0);
  expectRefused((p.perception / "occupancy.ot").string() + " " + (other / "plan.json").string(),
                "plan.json: occupancy_occupied_voxels: planned on a map of", dir);
  write(dir.path() / "broken.json", "{\"found\": true, \"action\": \"grasp\", \"segment\": 0, \"waypoints\": [{\"kind\": \"up\"}]}");
  expectRefused((dir.path() / "broken.json").string(), "broken.json: waypoints[0].kind: \"up\" is not a waypoint kind", dir);
  expectRefused((p.perception / "occupancy.ot").string() + " --views below", "views: \"below\" is not a view", dir);
}

}  // namespace
