#include <gtest/gtest.h>

#include "pilepick/core/error.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "temp_dir.h"

using namespace pilepick;
using pilepick::testing::sourcePath;
using pilepick::testing::TempDir;

namespace {

const Catalog& catalog() {
  static const Catalog c = Catalog::load(sourcePath("configs/catalog.yaml"));
  return c;
}

std::string scene(const std::string& camera, const std::string& objects) {
  return "seed: 3\ncamera:\n" + camera + "objects:\n" + objects;
}

const std::string kCamera = "  width: 64\n  height: 48\n  fx: 60\n  fy: 60\n";
const std::string kCan = "  - class: soda_can\n    pose: {position: [0, 0, 0.061], quaternion: [1, 0, 0, 0]}\n";

// The message of loading `text` as demo.yaml, or "no error".
std::string errorOf(const std::string& text) {
  TempDir dir;
  const std::string path = dir.write("demo.yaml", text);
  try {
    loadScene(path, catalog());
  } catch (const InputError& e) {
    std::string msg = e.what();
    return msg.substr(dir.path().string().size() + 1);
  }
  return "no error";
}

}  // namespace

TEST(SceneFile, DemoSceneLoads) {
  const Scene s = loadScene(sourcePath("datasets/scenes/demo.yaml"), catalog());
  EXPECT_EQ(s.objects.size(), 12u);
  EXPECT_EQ(s.camera.width, 640);
  EXPECT_DOUBLE_EQ(s.camera.fx, 615);
  EXPECT_FALSE(s.camera.noise.enabled);
}

TEST(SceneFile, ValidMinimalScene) { EXPECT_EQ(errorOf(scene(kCamera, kCan)), "no error"); }

TEST(SceneFile, UnknownClass) {
  const std::string objects = kCan + kCan + kCan + "  - class: cann\n    pose: {position: [0, 0, 0.1]}\n";
  const std::string msg = errorOf(scene(kCamera, objects));
  EXPECT_EQ(msg.substr(0, 50), "demo.yaml: objects[3].class: unknown class 'cann' ");
}

TEST(SceneFile, UnknownKeys) {
  EXPECT_EQ(errorOf("colour: red\n" + scene(kCamera, kCan)), "demo.yaml: colour: unknown key");
  EXPECT_EQ(errorOf(scene(kCamera + "  fz: 3\n", kCan)), "demo.yaml: camera.fz: unknown key");
  EXPECT_EQ(errorOf(scene(kCamera, "  - class: soda_can\n    pose: {position: [0, 0, 0.061], rot: [1, 0, 0, 0]}\n")),
            "demo.yaml: objects[0].pose.rot: unknown key");
}

TEST(SceneFile, NonNormalisableRotation) {
  EXPECT_EQ(errorOf(scene(kCamera, "  - class: soda_can\n    pose: {position: [0, 0, 0.061], quaternion: [0, 0, 0, 0]}\n")),
            "demo.yaml: objects[0].pose.quaternion: rotation cannot be normalised (zero quaternion)");
  EXPECT_EQ(errorOf(scene(kCamera, "  - class: soda_can\n    pose: {position: [0, 0, 0.061], quaternion: [.nan, 0, 0, 1]}\n")),
            "demo.yaml: objects[0].pose.quaternion[0]: not a finite number");
  EXPECT_EQ(errorOf(scene(kCamera, "  - class: soda_can\n    pose: {position: [0, 0, 0.061], quaternion: [1, 0, 0]}\n")),
            "demo.yaml: objects[0].pose.quaternion: expected a list of 4 numbers");
}

TEST(SceneFile, ObjectOutsideTheBin) {
  const std::string msg =
      errorOf(scene(kCamera, "  - class: soda_can\n    pose: {position: [0.5, 0, 0.061], quaternion: [1, 0, 0, 0]}\n"));
  EXPECT_EQ(msg.substr(0, 46), "demo.yaml: objects[0]: object outside the bin ");
  EXPECT_EQ(errorOf(scene(kCamera, "  - class: soda_can\n    pose: {position: [0, 0, 0.0], quaternion: [1, 0, 0, 0]}\n"))
                .substr(0, 46),
            "demo.yaml: objects[0]: object outside the bin ");
}

TEST(SceneFile, BadIntrinsicsAndImageSize) {
  EXPECT_EQ(errorOf(scene("  fx: 0\n", kCan)), "demo.yaml: camera.fx: must be positive, got 0.000000");
  EXPECT_EQ(errorOf(scene("  fy: -615\n", kCan)), "demo.yaml: camera.fy: must be positive, got -615.000000");
  EXPECT_EQ(errorOf(scene("  width: 0\n", kCan)), "demo.yaml: camera.width: image size must be in 1..8192, got 0");
  EXPECT_EQ(errorOf(scene("  height: 100000\n", kCan)),
            "demo.yaml: camera.height: image size must be in 1..8192, got 100000");
  EXPECT_EQ(errorOf(scene("  width: many\n", kCan)), "demo.yaml: camera.width: expected an integer, got 'many'");
  EXPECT_EQ(errorOf(scene("  near: 1\n  far: 0.5\n", kCan)), "demo.yaml: camera.far: must be greater than near");
}

TEST(SceneFile, MissingOrEmptyFile) {
  EXPECT_THROW(loadScene("/nonexistent/demo.yaml", catalog()), InputError);
  try {
    loadScene("/nonexistent/demo.yaml", catalog());
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/demo.yaml: cannot open file (No such file or directory)");
  }
  EXPECT_EQ(errorOf(""), "demo.yaml: empty document");
  EXPECT_EQ(errorOf("seed: 1\n"), "demo.yaml: objects: missing");
  EXPECT_EQ(errorOf("objects: [{class: soda_can, pose: {position: [0, 0, 0.061]}}"),
            "demo.yaml: line 1: not valid YAML (end of sequence flow not found)");
}

TEST(SceneFile, EncodeReadsBackToTheSameScene) {
  Scene s = loadScene(sourcePath("datasets/scenes/demo.yaml"), catalog());
  s.camera.noise.enabled = true;
  s.camera.noise.seed = 9;
  s.objects[2].scale = 1.5;
  s.objects[2].pose.translation().z() += 0.05;
  s.objects[3].colour = Eigen::Vector3f(0.1f, 0.2f, 0.3f);
  TempDir dir;
  const Scene back = loadScene(dir.write("s.yaml", encodeScene(s)), catalog());
  ASSERT_EQ(back.objects.size(), s.objects.size());
  EXPECT_TRUE(back.camera.pose.isApprox(s.camera.pose, 1e-8));
  EXPECT_EQ(back.camera.noise.seed, 9u);
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    EXPECT_EQ(back.objects[i].class_name, s.objects[i].class_name);
    EXPECT_TRUE(back.objects[i].pose.isApprox(s.objects[i].pose, 1e-8));
    EXPECT_DOUBLE_EQ(back.objects[i].scale, s.objects[i].scale);
  }
  EXPECT_TRUE(back.objects[3].colour->isApprox(Eigen::Vector3f(0.1f, 0.2f, 0.3f)));
}
