// Point-cloud regression tests: `pilepick perceive` on each committed frame of
// datasets/regression/ (cloud.pcd + camera.yaml + masks.json) must reproduce its
// expected/segments.json and expected/occlusion.json within the tolerances below.
// Copy this file for your own frames; remake the goldens with tools/make-regression.sh.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

using namespace pilepick::testing;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr double kPosition = 0.002;   // m: centroids and tops
constexpr double kBox = 0.003;        // m: box centres and sizes
constexpr double kFullBox = 0.005;    // m: the hidden extent
constexpr double kPointShare = 0.02;  // of the visible points
constexpr double kFraction = 0.02;    // of the hidden fraction

json load(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

double distance(const json& a, const json& b) {
  double s = 0;
  for (int k = 0; k < 3; ++k) s += std::pow(a[k].get<double>() - b[k].get<double>(), 2);
  return std::sqrt(s);
}

std::set<int> ids(const json& a) { return a.get<std::set<int>>(); }

std::vector<std::string> frames() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(sourcePath("datasets/regression")))
    if (fs::exists(e.path() / "cloud.pcd")) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

class PerceiveRegression : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(PerceiveRegression, MatchesTheGoldenOutput) {
  const fs::path dir = sourcePath("datasets/regression/" + GetParam());
  const TempDir scratch;
  const fs::path out = scratch.path() / "out";
  const CliResult r = runPilepick("perceive --cloud " + (dir / "cloud.pcd").string() + " --camera " +
                                      (dir / "camera.yaml").string() + " --masks " + (dir / "masks.json").string() +
                                      " --out " + out.string(),
                                  scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const json got = load(out / "segments.json"), want = load(dir / "expected/segments.json");
  ASSERT_EQ(got["segments"].size(), want["segments"].size());
  for (std::size_t i = 0; i < want["segments"].size(); ++i) {
    const json &g = got["segments"][i], &w = want["segments"][i];
    SCOPED_TRACE("segment " + std::to_string(i) + " (" + w["class"].get<std::string>() + ")");
    EXPECT_EQ(g["class"], w["class"]);
    const double points = w["visible_points"].get<double>();
    EXPECT_NEAR(g["visible_points"].get<double>(), points, std::max(5.0, kPointShare * points));
    EXPECT_NEAR(g["hidden_fraction"].get<double>(), w["hidden_fraction"].get<double>(), kFraction);
    EXPECT_LE(distance(g["centroid"], w["centroid"]), kPosition);
    EXPECT_LE(distance(g["top"], w["top"]), kPosition);
    EXPECT_LE(distance(g["box"]["center"], w["box"]["center"]), kBox);
    EXPECT_LE(distance(g["box"]["size"], w["box"]["size"]), kBox);
    EXPECT_LE(distance(g["full_box"]["center"], w["full_box"]["center"]), kFullBox);
    EXPECT_LE(distance(g["full_box"]["size"], w["full_box"]["size"]), kFullBox);
    EXPECT_EQ(ids(g["occluders"]), ids(w["occluders"]));
    EXPECT_EQ(ids(g["occludees"]), ids(w["occludees"]));
  }

  const json ge = load(out / "occlusion.json")["edges"], we = load(dir / "expected/occlusion.json")["edges"];
  ASSERT_EQ(ge.size(), we.size());
  for (std::size_t k = 0; k < we.size(); ++k) {
    EXPECT_EQ(ge[k]["occluder"], we[k]["occluder"]);
    EXPECT_EQ(ge[k]["occludee"], we[k]["occludee"]);
    EXPECT_EQ(ge[k]["ambiguous"], we[k]["ambiguous"]);
    const double front = we[k]["occluder_front_px"].get<double>();
    EXPECT_NEAR(ge[k]["occluder_front_px"].get<double>(), front, std::max(3.0, 0.05 * front));
  }
}

INSTANTIATE_TEST_SUITE_P(Frames, PerceiveRegression, ::testing::ValuesIn(frames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });
