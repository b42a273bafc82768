// pilepick perceive on recorded RGB-D as sensors and datasets store it: depth and colour
// images with a camera file, BOP images, unorganized clouds; and their bad variants.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pilepick/core/pcd_writer.h"
#include "pilepick/core/random.h"
#include "pilepick/fusion/pcd_reader.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/sensor/depth_camera.h"
#include "pilepick/viz/png.h"
#include "run_cli.h"

using namespace pilepick;
using namespace pilepick::testing;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json readJson(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// `perceive ARGS --out DIR/NAME` must succeed; its segments.json.
json perceive(const std::string& args, const std::string& name, const TempDir& dir) {
  const fs::path out = dir.path() / name;
  const CliResult r = runPilepick("perceive " + args + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
  return r.exit_code == 0 ? readJson(out / "segments.json") : json();
}

// The same segments: as many, each within `mm` of the other's centroid and 1 % of its points.
void expectSameSegments(const json& a, const json& b, double mm, std::size_t at_least = 3) {
  ASSERT_TRUE(a.contains("segments") && b.contains("segments"));
  ASSERT_EQ(a["segments"].size(), b["segments"].size());
  ASSERT_GE(a["segments"].size(), at_least);
  for (std::size_t i = 0; i < a["segments"].size(); ++i) {
    const json &x = a["segments"][i], &y = b["segments"][i];
    const double px = x["visible_points"].get<double>(), py = y["visible_points"].get<double>();
    EXPECT_LE(std::abs(px - py), 0.01 * px) << i;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(x["centroid"][k].get<double>(), y["centroid"][k].get<double>(), mm / 1000) << i;
  }
}

// The default scene rendered by the CLI: depth.png, rgb.png, camera.yaml, cloud.pcd.
fs::path rendered(const TempDir& dir) {
  const fs::path out = dir.path() / "render";
  const CliResult r = runPilepick("render " + sourcePath("datasets/scenes/demo.yaml") + " --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

void expectRefused(const TempDir& dir, const std::string& args, const std::string& file, const std::string& words) {
  const fs::path out = dir.path() / "refused";
  const CliResult r = runPilepick("perceive " + args + " --segmenter cluster --out " + out.string(), dir);
  EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_EQ(r.err.rfind(file, 0), 0u) << r.err;
  EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << args << ": output left behind";
}

}  // namespace

TEST(RecordedInputCli, DepthAndColourImagesGiveTheSegmentsOfTheCloud) {
  const TempDir dir;
  const fs::path r = rendered(dir);
  const std::string camera = " --camera " + (r / "camera.yaml").string() + " --segmenter cluster";
  const json cloud = perceive("--cloud " + (r / "cloud.pcd").string() + camera, "cloud", dir);
  const json images = perceive("--depth " + (r / "depth.png").string() + " --rgb " + (r / "rgb.png").string() + camera, "images", dir);
  expectSameSegments(cloud, images, 1.0);
  EXPECT_EQ(images["camera"]["world_T_camera"], cloud["camera"]["world_T_camera"]);  // the file's pose
  EXPECT_FALSE(images.contains("camera_pose_estimate"));
  // Depth alone works for depth-only segmenters.
  expectSameSegments(cloud, perceive("--depth " + (r / "depth.png").string() + camera, "depth", dir), 1.0);
}

TEST(RecordedInputCli, ColourFromAnotherCameraIsRegisteredToTheDepth) {
  const TempDir dir;
  const fs::path r = rendered(dir);
  // A colour camera at the depth camera's pose with half its resolution: its pixel (u, v)
  // sees what the depth pixel (2u, 2v) sees.
  const Image<std::uint8_t> full = readPng((r / "rgb.png").string());
  Image<std::uint8_t> half(full.width / 2, full.height / 2, 3);
  for (int v = 0; v < half.height; ++v)
    for (int u = 0; u < half.width; ++u)
      for (int c = 0; c < 3; ++c)
        half.data[3 * (static_cast<std::size_t>(v) * half.width + u) + c] =
            full.data[3 * (static_cast<std::size_t>(2 * v) * full.width + 2 * u) + c];
  CameraModel colour = loadCamera((r / "camera.yaml").string());
  colour.width /= 2;
  colour.height /= 2;
  colour.fx /= 2;
  colour.fy /= 2;
  colour.cx /= 2;
  colour.cy /= 2;
  const std::string args = "--depth " + (r / "depth.png").string() + " --camera " + (r / "camera.yaml").string() + " --rgb " +
                           dir.write("half.png", encodePng(half)) + " --rgb-camera " +
                           dir.write("colour.yaml", encodeCamera(colour)) + " --segmenter cluster";
  const fs::path out = dir.path() / "registered";
  const CliResult run = runPilepick("perceive " + args + " --out " + out.string(), dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // The fused cloud carries the registered colour: at the even pixels, the original's.
  const RecordedCloud fused = readPcd(out / "cloud.pcd");
  ASSERT_EQ(fused.rgb.width, full.width);
  std::size_t same = 0, compared = 0;
  for (int v = 0; v < full.height; v += 2)
    for (int u = 0; u < full.width; u += 2) {
      const std::size_t i = static_cast<std::size_t>(v) * full.width + u;
      if (!std::isfinite(fused.cloud.data[3 * i + 2])) continue;
      ++compared;
      same += std::equal(&fused.rgb.data[3 * i], &fused.rgb.data[3 * i] + 3, &full.data[3 * i]);
    }
  EXPECT_GT(compared, 10000u);
  EXPECT_GE(same, compared * 99 / 100);
  // Without the colour camera's pose there is nothing to register with.
  CameraModel no_pose_colour = colour;
  std::string yaml = encodeCamera(no_pose_colour);
  yaml = yaml.substr(0, yaml.find("pose:"));
  const std::string no_pose = dir.write("no_pose.yaml", yaml);
  expectRefused(dir, "--depth " + (r / "depth.png").string() + " --camera " + (r / "camera.yaml").string() + " --rgb " +
                         (dir.path() / "half.png").string() + " --rgb-camera " + no_pose,
                no_pose, "poses");
}

TEST(RecordedInputCli, AnUnorganizedCloudProjectedBackGivesTheSameSegments) {
  const TempDir dir;
  const fs::path r = rendered(dir);
  const Catalog catalog = Catalog::load(sourcePath("configs/catalog.yaml"));
  const Frame frame = renderScene(loadScene(sourcePath("datasets/scenes/demo.yaml"), catalog), catalog);
  // Its points in a random order, in one row, as a merged or exported cloud comes.
  const std::size_t n = frame.cloud.pixels();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  Rng rng(11);
  for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
  Image<float> row(static_cast<int>(n), 1, 3);
  Image<std::uint8_t> colours(static_cast<int>(n), 1, 3);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      row.data[3 * i + k] = frame.cloud.data[3 * order[i] + k];
      colours.data[3 * i + k] = frame.rgb.data[3 * order[i] + k];
    }
  const std::string shuffled = dir.write("shuffled.pcd", encodePcd(row, &colours));
  const std::string camera = " --camera " + (r / "camera.yaml").string() + " --segmenter cluster";
  const json organized = perceive("--cloud " + (r / "cloud.pcd").string() + camera, "organized", dir);
  const json projected = perceive("--cloud " + shuffled + camera, "projected", dir);
  expectSameSegments(organized, projected, 1.0);
  EXPECT_NE(projected["input"].get<std::string>().find("projected"), std::string::npos) << projected["input"];
  // The colours went back to their pixels too.
  EXPECT_EQ(slurp(dir.path() / "organized" / "overlay.png"), slurp(dir.path() / "projected" / "overlay.png"));
  // The same points in the world frame, as a merged cloud comes, with the camera's pose.
  Image<float> world = row;
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Map<Eigen::Vector3f> p(&world.data[3 * i]);
    if (p.allFinite()) p = (frame.camera.pose.cast<float>() * Eigen::Vector3f(p)).eval();
  }
  const std::string in_world = dir.write("world.pcd", encodePcd(world, &colours));
  expectSameSegments(organized, perceive("--cloud " + in_world + " --cloud-frame world" + camera, "world", dir), 1.0);
}

TEST(RecordedInputCli, WithoutAPoseUpComesFromTheFloor) {
  const TempDir dir;
  const fs::path r = rendered(dir);
  // The camera file without its pose, as a sensor's intrinsics come.
  const std::string yaml = slurp(r / "camera.yaml");
  const std::string no_pose = dir.write("intrinsics.yaml", yaml.substr(0, yaml.find("pose:")));
  const json s = perceive("--depth " + (r / "depth.png").string() + " --camera " + no_pose + " --segmenter cluster", "nopose", dir);
  ASSERT_TRUE(s.contains("camera_pose_estimate"));
  EXPECT_EQ(s["camera_pose_estimate"]["from"], "support plane");
  EXPECT_LT(s["camera_pose_estimate"]["residual"].get<double>(), 0.002);
  // The demo camera is 0.6 m above the bin's floor; the floor is now z = 0.
  EXPECT_NEAR(s["camera"]["world_T_camera"][11].get<double>(), 0.6, 0.01);
  for (const json& seg : s["segments"]) EXPECT_GT(seg["top"][2].get<double>(), 0.005);
}

TEST(RecordedInputCli, ABopImageLiesWhereItsObjectsAre) {
  const TempDir dir;
  std::string config = slurp(sourcePath("configs/datagen/smoke.yaml"));
  config = std::regex_replace(config, std::regex("piles: 3"), "piles: 1");
  const fs::path data = dir.path() / "bop";
  const CliResult g = runPilepick("dataset generate --quiet --config " + dir.write("one.yaml", config) + " --out " + data.string(), dir);
  ASSERT_EQ(g.exit_code, 0) << g.err;
  const fs::path scene = data / "train" / "000000";
  // The file segmenter with the dataset's own full masks, NAME_CLASS.png.
  const Catalog catalog = Catalog::load(sourcePath("configs/catalog.yaml"));
  const json gt = readJson(scene / "scene_gt.json")["0"];
  const fs::path masks = dir.path() / "masks";
  fs::create_directories(masks);
  std::vector<Eigen::Vector3d> centres;  // world, from the ground truth
  const json cam = readJson(scene / "scene_camera.json")["0"];
  Eigen::Matrix3d r;
  for (int k = 0; k < 9; ++k) r(k / 3, k % 3) = cam["cam_R_w2c"][k].get<double>();
  const Eigen::Vector3d t(cam["cam_t_w2c"][0].get<double>() / 1000, cam["cam_t_w2c"][1].get<double>() / 1000,
                          cam["cam_t_w2c"][2].get<double>() / 1000);
  for (std::size_t k = 0; k < gt.size(); ++k) {
    const ObjectClass* c = catalog.findId(gt[k]["obj_id"].get<int>());
    ASSERT_NE(c, nullptr);
    char name[32];
    std::snprintf(name, sizeof name, "000000_%06zu.png", k);
    fs::copy_file(scene / "mask" / name, masks / (std::to_string(k) + "_" + c->name + ".png"));
    const Eigen::Vector3d in_camera(gt[k]["cam_t_m2c"][0].get<double>() / 1000, gt[k]["cam_t_m2c"][1].get<double>() / 1000,
                                    gt[k]["cam_t_m2c"][2].get<double>() / 1000);
    centres.push_back(r.transpose() * (in_camera - t));
  }
  const json s = perceive("--bop " + (data / "train").string() + " --scene 0 --image 0 --segmenter file --masks " + masks.string(),
                          "bop", dir);
  ASSERT_FALSE(s.is_null());
  EXPECT_FALSE(s.contains("camera_pose_estimate"));  // scene_camera.json gives the pose
  int near_their_object = 0, seen = 0;
  for (const json& seg : s["segments"]) {
    if (seg["visible_points"].get<int>() < 50) continue;
    ++seen;
    const Eigen::Vector3d c(seg["centroid"][0].get<double>(), seg["centroid"][1].get<double>(), seg["centroid"][2].get<double>());
    std::size_t nearest = 0;
    for (std::size_t k = 1; k < centres.size(); ++k)
      if ((centres[k] - c).norm() < (centres[nearest] - c).norm()) nearest = k;
    const int id = seg["class_id"].get<int>();
    near_their_object += gt[nearest]["obj_id"].get<int>() == id && (centres[nearest] - c).norm() < 0.06;
  }
  EXPECT_GE(seen, 3);
  EXPECT_EQ(near_their_object, seen);
  // Decisions and plans read the recorded perception as they read a scene's.
  const std::string target = s["segments"][0]["class"].get<std::string>();
  const std::string folder = " --perception " + (dir.path() / "bop").string() + " --target " + target;
  const CliResult d = runPilepick("decide" + folder + " --out " + (dir.path() / "decide").string(), dir);
  EXPECT_EQ(d.exit_code, 0) << d.err;
  EXPECT_TRUE(fs::exists(dir.path() / "decide" / "decision.json"));
  const CliResult p = runPilepick("plan" + folder + " --out " + (dir.path() / "plan").string(), dir);
  EXPECT_EQ(p.exit_code, 0) << p.err;
  EXPECT_TRUE(fs::exists(dir.path() / "plan" / "plan.json"));
}

TEST(RecordedInputCli, RecordedCloudsRoundTripAsDepthImages) {
  const fs::path folder = sourcePath("../shared/recorded");
  if (!fs::is_directory(folder)) GTEST_SKIP() << "no recorded clouds at " << folder;
  for (const auto& e : fs::directory_iterator(folder)) {
    if (e.path().extension() != ".pcd") continue;
    const TempDir dir;
    const json cloud = perceive("--cloud " + e.path().string() + " --segmenter cluster", "cloud", dir);
    // Its depth as a sensor stores it: 16-bit millimetres, with the intrinsics perceive fitted.
    const RecordedCloud rec = readPcd(e.path());
    Image<std::uint16_t> depth(rec.cloud.width, rec.cloud.height, 1, 0);
    for (std::size_t i = 0; i < depth.pixels(); ++i) {
      const float z = rec.cloud.data[3 * i + 2];
      if (std::isfinite(z)) depth.data[i] = static_cast<std::uint16_t>(std::lround(z * 1000));
    }
    const std::string png = dir.write("depth.png", encodePng16(depth));
    const std::string colour = rec.rgb.empty() ? "" : " --rgb " + dir.write("rgb.png", encodePng(rec.rgb));
    const json images = perceive("--depth " + png + colour + " --camera " + (dir.path() / "cloud" / "camera.yaml").string() +
                                     " --segmenter cluster",
                                 "images", dir);
    EXPECT_EQ(cloud["segments"].size(), images["segments"].size()) << e.path();
    if (cloud["segments"].size() == images["segments"].size()) expectSameSegments(cloud, images, 3.0, 1);
  }
}

TEST(RecordedInputCli, BadRecordedInputIsRefusedInOneLine) {
  const TempDir dir;
  const fs::path r = rendered(dir);
  const std::string depth = (r / "depth.png").string(), rgb = (r / "rgb.png").string(), camera = (r / "camera.yaml").string();
  // An 8-bit image where depth belongs.
  expectRefused(dir, "--depth " + rgb + " --camera " + camera, rgb, "16-bit");
  // Colour of another size, with no extrinsics to register it.
  Image<std::uint8_t> small(320, 240, 3, 90);
  const std::string small_rgb = dir.write("small.png", encodePng(small));
  expectRefused(dir, "--depth " + depth + " --rgb " + small_rgb + " --camera " + camera, small_rgb, "320x240");
  // Camera files: fx <= 0, a missing field, none at all.
  const std::string yaml = slurp(r / "camera.yaml");
  const std::string bad_fx = dir.write("fx.yaml", std::regex_replace(yaml, std::regex("fx: [0-9.]+"), "fx: -615"));
  expectRefused(dir, "--depth " + depth + " --camera " + bad_fx, bad_fx, "fx");
  const std::string no_fy = dir.write("fy.yaml", std::regex_replace(yaml, std::regex("fy: [0-9.]+\n"), ""));
  expectRefused(dir, "--depth " + depth + " --camera " + no_fy, no_fy, "missing");
  expectRefused(dir, "--depth " + depth, depth, "--camera");
  const std::string bop_fx = dir.write("scene_camera.json", R"({"0": {"cam_K": [0, 0, 320, 0, 615, 240, 0, 0, 1]}})");
  expectRefused(dir, "--depth " + depth + " --camera " + bop_fx, bop_fx, "fx");
  // A BOP folder without the scene or the image.
  const fs::path bop = dir.path() / "bop" / "000000";
  fs::create_directories(bop / "depth");
  fs::copy_file(depth, bop / "depth" / "000000.png");
  expectRefused(dir, "--bop " + (dir.path() / "bop").string() + " --scene 4 --image 0", (dir.path() / "bop").string(), "000004");
  expectRefused(dir, "--bop " + (dir.path() / "bop").string() + " --scene 0 --image 9", bop.string(), "no image 9");
  // An unorganized cloud without a camera.
  Image<float> row(100, 1, 3, 0.5f);
  const std::string unorganized = dir.write("row.pcd", encodePcd(row, nullptr));
  expectRefused(dir, "--cloud " + unorganized, unorganized, "give --camera");
}
