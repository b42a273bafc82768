// The page `pilepick view --html` writes, opened in a real browser (headless Chromium with
// software WebGL, no network): the voxels show, and switching their layer off hides them.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "pilepick/viz/png.h"
#include "run_cli.h"

using namespace pilepick::testing;
namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 800, kHeight = 600;

bool haveChromium() { return std::system("command -v chromium > /dev/null 2>&1") == 0; }

// A screenshot of `page` (with `hash` after its URL), once the page has drawn its frame.
pilepick::Image<std::uint8_t> screenshot(const fs::path& page, const std::string& hash, const TempDir& dir) {
  const fs::path shot = dir.path() / ("shot" + std::to_string(std::hash<std::string>()(hash)) + ".png");
  const std::string cmd = "chromium --headless --no-sandbox --disable-gpu --use-gl=angle --use-angle=swiftshader "
                          "--enable-unsafe-swiftshader --no-first-run --disable-extensions --window-size=" +
                          std::to_string(kWidth) + "," + std::to_string(kHeight) +
                          " --virtual-time-budget=15000 --screenshot=" + shot.string() + " 'file://" +
                          fs::absolute(page).string() + hash + "' > " + (dir.path() / "chromium.log").string() + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return pilepick::readPng(shot.string());
}

// Pixels of the right three quarters (the switches and legend sit top left) that are not
// the page's white background.
std::size_t drawnPixels(const pilepick::Image<std::uint8_t>& img) {
  std::size_t n = 0;
  for (int v = 0; v < img.height; ++v)
    for (int u = img.width / 4; u < img.width; ++u)
      if (img.at(u, v, 0) < 235 || img.at(u, v, 1) < 235 || img.at(u, v, 2) < 235) ++n;
  return n;
}

TEST(ViewPage, TheVoxelsShowInABrowserAndTheirSwitchHidesThem) {
  ASSERT_TRUE(haveChromium()) << "chromium is not installed (tools/install-deps.sh installs it)";
  const TempDir dir;
  const fs::path perception = dir.path() / "perceive", page = dir.path() / "view.html";
  ASSERT_EQ(runPilepick("perceive " + sourcePath("datasets/scenes/demo.yaml") + " --out " + perception.string(), dir).exit_code, 0);
  const CliResult r = runPilepick("view " + (perception / "occupancy.ot").string() + " --html " + page.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const pilepick::Image<std::uint8_t> on = screenshot(page, "", dir);
  ASSERT_EQ(on.width, kWidth);
  ASSERT_EQ(on.height, kHeight);
  const std::size_t shown = drawnPixels(on);
  // The pile fills a good part of the view, around its middle.
  EXPECT_GT(shown, static_cast<std::size_t>(kWidth * kHeight / 20));
  const int cu = kWidth * 5 / 8, cv = kHeight / 2;
  std::size_t centre = 0;
  for (int v = cv - 60; v < cv + 60; ++v)
    for (int u = cu - 80; u < cu + 80; ++u) centre += on.at(u, v, 0) < 235 || on.at(u, v, 1) < 235 || on.at(u, v, 2) < 235;
  EXPECT_GT(centre, 160u * 120u / 4);

  // The occupied layer switched off when the page opens: nothing of the pile is left.
  const std::size_t hidden = drawnPixels(screenshot(page, "#hide=occupied", dir));
  EXPECT_LT(hidden, shown / 20) << shown << " drawn pixels with the voxels, " << hidden << " without";
}

}  // namespace
