// Pictures of view scenes: where a voxel lands, which faces are kept, the haze of faint
// layers, tubes, and bytes that do not depend on the threads.
#include <gtest/gtest.h>

#include "pilepick/sensor/view_renderer.h"

using namespace pilepick;

namespace {

ViewLayer blocksLayer(const std::string& name, std::vector<ViewBlock> blocks) {
  ViewLayer l;
  l.name = name;
  l.blocks = std::move(blocks);
  return l;
}

ViewBlock voxel(float x, float y, float z, float edge, Rgb colour) {
  return {Eigen::Vector3f(x, y, z), Eigen::Vector3f::Constant(edge), colour, -1};
}

bool isBackground(const Image<std::uint8_t>& img, int u, int v) {
  return img.at(u, v, 0) == 255 && img.at(u, v, 1) == 255 && img.at(u, v, 2) == 255;
}

// A red voxel and a blue one far apart: the red one shows where the camera model puts it.
TEST(ViewRenderer, AVoxelAppearsAtThePixelTheCameraModelProjectsItTo) {
  ViewScene scene;
  const Eigen::Vector3f red(0.1025f, -0.0525f, 0.0125f);
  scene.layers.push_back(blocksLayer("occupied", {voxel(red.x(), red.y(), red.z(), 0.005f, {230, 25, 75}),
                                                  voxel(-0.2f, 0.15f, 0.0f, 0.005f, {0, 0, 200})}));
  const CameraModel top = standardViews(scene.bounds(), {"top"}, 320, 240).front();
  const ViewRenderer renderer(scene);
  const Image<std::uint8_t> img = renderer.render(top);
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);
  const auto px = pixelOf(top, (red + Eigen::Vector3f(0, 0, 0.0025f)).cast<double>());
  ASSERT_TRUE(px);
  ASSERT_GE(px->x(), 0);
  ASSERT_LT(px->x(), 320);
  // Red dominates at the projection (shaded, so not the exact colour)...
  EXPECT_GT(img.at(px->x(), px->y(), 0), 2 * img.at(px->x(), px->y(), 2));
  EXPECT_FALSE(isBackground(img, px->x(), px->y()));
  // ... and +x is to the right, +y up the image, as the top view promises.
  const auto blue = pixelOf(top, Eigen::Vector3d(-0.2, 0.15, 0.0025));
  ASSERT_TRUE(blue);
  EXPECT_LT(blue->x(), px->x());
  EXPECT_LT(blue->y(), px->y());
  EXPECT_GT(img.at(blue->x(), blue->y(), 2), 2 * img.at(blue->x(), blue->y(), 0));
  // Half-way between them there is nothing.
  EXPECT_TRUE(isBackground(img, (px->x() + blue->x()) / 2, (px->y() + blue->y()) / 2));
}

TEST(ViewRenderer, BlocksInsideASolidAreLeftOut) {
  std::vector<ViewBlock> cube;
  for (int x = 0; x < 5; ++x)
    for (int y = 0; y < 5; ++y)
      for (int z = 0; z < 5; ++z) cube.push_back(voxel(0.005f * (x + 0.5f), 0.005f * (y + 0.5f), 0.005f * (z + 0.5f), 0.005f, {9, 9, 9}));
  ViewScene scene;
  scene.layers.push_back(blocksLayer("occupied", cube));
  // 125 voxels; the 27 inside cannot be seen from anywhere.
  const ViewRenderer solid(scene);
  EXPECT_EQ(solid.primitives(), 98u);
  // Blocks off the grid of their size (cloud points) are all kept.
  ViewScene loose;
  loose.layers.push_back(blocksLayer("cloud", {voxel(0.0011f, 0, 0, 0.003f, {9, 9, 9}), voxel(0.0041f, 0, 0, 0.003f, {9, 9, 9})}));
  EXPECT_EQ(ViewRenderer(loose).primitives(), 2u);
  // What is left out changes nothing in the picture: the same solid with every voxel kept
  // (each a hair longer along x, so none is a cube of the grid any more) looks the same.
  for (ViewBlock& b : scene.layers[0].blocks) b.size.x() *= 1.0001f;
  const CameraModel iso = standardViews(scene.bounds(), {"iso"}, 120, 90).front();
  EXPECT_EQ(ViewRenderer(scene).primitives(), 125u);
  const Image<std::uint8_t> a = solid.render(iso), b = ViewRenderer(scene).render(iso);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.data.size(); ++i) differ += a.data[i] != b.data[i];
  EXPECT_LT(differ, a.data.size() / 200);
}

TEST(ViewRenderer, AFaintLayerVeilsWithoutHiding) {
  ViewScene scene;
  scene.layers.push_back(blocksLayer("occupied", {voxel(0, 0, 0, 0.01f, {230, 25, 75})}));
  const CameraModel top = standardViews(scene.bounds(), {"top"}, 160, 120).front();
  const Image<std::uint8_t> clear = ViewRenderer(scene).render(top);
  ViewLayer haze = blocksLayer("unknown", {voxel(0, 0, 0.02f, 0.02f, {90, 110, 170})});
  haze.opacity = 0.2f;
  scene.layers.push_back(haze);
  const Image<std::uint8_t> veiled = ViewRenderer(scene).render(top);  // same camera: the haze is above
  const int cu = 80, cv = 60;
  // The voxel still shows through, dimmed towards the haze's colour...
  EXPECT_GT(veiled.at(cu, cv, 0), veiled.at(cu, cv, 2));
  EXPECT_NE(veiled.at(cu, cv, 0), clear.at(cu, cv, 0));
  // ... and a switched-off layer is not drawn at all.
  scene.layers.back().visible = false;
  EXPECT_EQ(ViewRenderer(scene).render(top).data, clear.data);
}

TEST(ViewRenderer, TubesAndOrientedBoxesAreDrawn) {
  ViewScene scene;
  ViewLayer path;
  path.name = "path";
  ViewTube tube;
  tube.points = {Eigen::Vector3f(-0.1f, 0, 0), Eigen::Vector3f(0.1f, 0, 0)};
  tube.radius = 0.004f;
  tube.colour = {0, 200, 0};
  path.tubes.push_back(tube);
  OrientedBox box;
  box.center = Eigen::Vector3d(0, 0.08, 0);
  box.size = Eigen::Vector3d(0.04, 0.02, 0.02);
  box.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  path.boxes.push_back({box, {0, 0, 200}, -1});
  scene.layers.push_back(path);
  const CameraModel top = standardViews(scene.bounds(), {"top"}, 200, 200).front();
  const Image<std::uint8_t> img = ViewRenderer(scene).render(top);
  const auto mid = pixelOf(top, Eigen::Vector3d(0.05, 0, 0.004));
  const auto centre = pixelOf(top, Eigen::Vector3d(0, 0.08, 0.01));
  ASSERT_TRUE(mid && centre);
  EXPECT_GT(img.at(mid->x(), mid->y(), 1), 2 * img.at(mid->x(), mid->y(), 0));
  EXPECT_GT(img.at(centre->x(), centre->y(), 2), 2 * img.at(centre->x(), centre->y(), 1));
}

TEST(ViewRenderer, ThePictureDoesNotDependOnTheThreads) {
  ViewScene scene;
  std::vector<ViewBlock> blocks;
  for (int i = 0; i < 400; ++i)
    blocks.push_back(voxel(0.005f * (i % 20 + 0.5f), 0.005f * (i / 20 + 0.5f), 0.005f * ((i * 7) % 5 + 0.5f), 0.005f,
                           {static_cast<std::uint8_t>(i), 100, 200}));
  scene.layers.push_back(blocksLayer("occupied", blocks));
  const ViewRenderer renderer(scene);
  for (const CameraModel& c : standardViews(scene.bounds(), {"top", "front", "side", "iso"}, 240, 180)) {
    ViewRenderOptions one, two;
    one.threads = 1;
    two.threads = 2;
    EXPECT_EQ(renderer.render(c, one).data, renderer.render(c, two).data);
  }
}

TEST(ViewRenderer, BadViewsAreRefused) {
  ViewScene scene;
  EXPECT_THROW(standardViews(scene.bounds(), {"top"}, 100, 100), std::invalid_argument);  // nothing to frame
  scene.layers.push_back(blocksLayer("occupied", {voxel(0, 0, 0, 0.01f, {1, 2, 3})}));
  EXPECT_THROW(standardViews(scene.bounds(), {"below"}, 100, 100), std::invalid_argument);
  EXPECT_THROW(standardViews(scene.bounds(), {"top"}, 8, 100), std::invalid_argument);
}

}  // namespace
