#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pilepick/core/mask.h"
#include "pilepick/viz/png.h"
#include "run_cli.h"

using namespace pilepick;
using namespace pilepick::testing;
namespace fs = std::filesystem;

TEST(RenderCli, DemoSceneWritesEveryFileAndFrameJsonAgreesWithTheMasks) {
  TempDir dir;
  const fs::path out = dir.path() / "demo";
  const CliResult r = runPilepick("render " + sourcePath("datasets/scenes/demo.yaml") + " --out " + out.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"rgb.png", "depth.png", "cloud.pcd", "visible.png", "overlay.png", "frame.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  nlohmann::json j;
  std::ifstream(out / "frame.json") >> j;
  EXPECT_EQ(j["camera"]["width"], 640);
  EXPECT_EQ(j["camera"]["fx"], 615.0);
  ASSERT_EQ(j["objects"].size(), 12u);
  const Image<std::uint16_t> visible = readPng16((out / "visible.png").string());
  for (std::size_t i = 0; i < j["objects"].size(); ++i) {
    const auto& o = j["objects"][i];
    SCOPED_TRACE(o["class"].get<std::string>());
    const Image<std::uint8_t> full = readPng((out / o["mask"].get<std::string>()).string());
    const Image<std::uint8_t> vis = readPng((out / o["mask_visib"].get<std::string>()).string());
    std::size_t all = 0, seen = 0;
    for (std::size_t p = 0; p < full.data.size(); ++p) {
      ASSERT_TRUE(full.data[p] == 0 || full.data[p] == 255);
      ASSERT_TRUE(vis.data[p] == 0 || vis.data[p] == 255);
      ASSERT_TRUE(!vis.data[p] || full.data[p]);                     // full contains visible
      ASSERT_EQ(vis.data[p] != 0, visible.data[p] == i + 1);         // visible mask = instance map
      all += full.data[p] != 0;
      seen += vis.data[p] != 0;
    }
    EXPECT_EQ(o["px_count_all"], all);
    EXPECT_EQ(o["px_count_visib"], seen);
    EXPECT_DOUBLE_EQ(o["visib_fract"].get<double>(), all ? double(seen) / all : 0.0);
    Mask m(full.width, full.height);
    for (std::size_t p = 0; p < full.data.size(); ++p) m.data[p] = full.data[p] != 0;
    const PixelBox b = boundingBox(m);
    EXPECT_EQ(o["bbox_obj"], nlohmann::json({b.x, b.y, b.width, b.height}));
  }
  const Image<std::uint16_t> depth = readPng16((out / "depth.png").string());
  EXPECT_EQ(depth.width, 640);
  EXPECT_GT(depth.at(320, 240), 300);  // millimetres, within the working range
  EXPECT_LT(depth.at(320, 240), 700);
  // Nothing temporary is left behind.
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(RenderCli, EverySubcommandHasHelp) {
  TempDir dir;
  const CliResult top = runPilepick("--help", dir);
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("render"), std::string::npos);
  for (const char* sub : {"render", "pile", "dataset", "dataset generate", "dataset stats", "train", "segment", "eval"}) {
    const CliResult r = runPilepick(std::string(sub) + " --help", dir);
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("Usage:"), std::string::npos) << sub;
    EXPECT_NE(top.out.find(std::string(sub).substr(0, std::string(sub).find(' '))), std::string::npos) << sub;
  }
}

TEST(RenderCli, MissingArgumentIsBadInput) {
  TempDir dir;
  EXPECT_EQ(runPilepick("render", dir).exit_code, 2);
  EXPECT_EQ(runPilepick("", dir).exit_code, 2);
}
