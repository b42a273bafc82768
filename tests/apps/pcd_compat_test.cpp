#include <cmath>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "run_cli.h"

using namespace pilepick::testing;

TEST(PcdCompat, RenderedCloudOpensInPclAsAnOrganizedCloud) {
  TempDir dir;
  const auto out = dir.path() / "demo";
  ASSERT_EQ(runPilepick("render " + sourcePath("datasets/scenes/demo.yaml") + " --out " + out.string(), dir).exit_code, 0);
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  ASSERT_EQ(pcl::io::loadPCDFile((out / "cloud.pcd").string(), cloud), 0);
  EXPECT_EQ(cloud.width, 640u);
  EXPECT_EQ(cloud.height, 480u);
  const auto& centre = cloud.at(320, 240);
  EXPECT_TRUE(std::isfinite(centre.z));
  EXPECT_GT(centre.z, 0.3f);
  EXPECT_LT(centre.z, 0.7f);
  EXPECT_NEAR(centre.x, centre.z * (320 - 320) / 615.0, 1e-6);
  EXPECT_FALSE(centre.r == 255 && centre.g == 255 && centre.b == 255);  // carries the RGB image
}
