#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "pilepick/core/error.h"
#include "pilepick/core/pcd_writer.h"
#include "pilepick/fusion/pcd_reader.h"
#include "temp_dir.h"

using namespace pilepick;
using namespace pilepick::testing;

namespace {

Image<float> smallCloud() {
  Image<float> xyz(4, 3, 3, NAN);
  for (int v = 0; v < 3; ++v)
    for (int u = 0; u < 4; ++u)
      if ((u + v) % 3)
        for (int c = 0; c < 3; ++c) xyz.at(u, v, c) = 0.1f * u + 0.01f * v + c;
  return xyz;
}

std::string errorOf(const std::string& path) {
  try {
    readPcd(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(PcdReader, ReadsWhatTheWriterWrote) {
  const TempDir dir;
  const Image<float> xyz = smallCloud();
  Image<std::uint8_t> rgb(4, 3, 3, 0);
  rgb.at(2, 1, 0) = 200;
  rgb.at(2, 1, 2) = 7;
  const RecordedCloud read = readPcd(dir.write("c.pcd", encodePcd(xyz, &rgb)));
  ASSERT_EQ(read.cloud.width, 4);
  ASSERT_EQ(read.cloud.height, 3);
  EXPECT_EQ(read.finite_points, 8u);
  for (std::size_t i = 0; i < xyz.data.size(); ++i)
    if (std::isnan(xyz.data[i])) EXPECT_TRUE(std::isnan(read.cloud.data[i]));
    else EXPECT_FLOAT_EQ(read.cloud.data[i], xyz.data[i]);
  EXPECT_EQ(read.rgb.at(2, 1, 0), 200);
  EXPECT_EQ(read.rgb.at(2, 1, 2), 7);
}

TEST(PcdReader, BadFilesGiveOneLineNamingTheProblem) {
  const TempDir dir;
  const std::string good = encodePcd(smallCloud(), nullptr);
  EXPECT_NE(errorOf((dir.path() / "missing.pcd").string()).find("does not exist"), std::string::npos);
  EXPECT_NE(errorOf(dir.write("empty.pcd", "")).find("empty"), std::string::npos);
  EXPECT_NE(errorOf(dir.write("truncated.pcd", good.substr(0, good.size() - 40))).find("DATA"), std::string::npos);
  EXPECT_NE(errorOf(dir.write("text.pcd", "hello\nworld\n")).find("header"), std::string::npos);
  std::string huge = good;
  huge.replace(huge.find("WIDTH 4"), 7, "WIDTH 99999");
  EXPECT_FALSE(errorOf(dir.write("huge.pcd", huge)).empty());
  std::string no_xyz = good;
  no_xyz.replace(no_xyz.find("FIELDS x y z"), 12, "FIELDS a b c");
  EXPECT_NE(errorOf(dir.write("noxyz.pcd", no_xyz)).find("x y z"), std::string::npos);
  for (const auto& e : {errorOf(dir.write("t2.pcd", good.substr(0, good.size() / 2)))}) EXPECT_NE(e.find("t2.pcd"), std::string::npos);
}

TEST(PcdReader, ReadsTheRecordedClouds) {
  const std::filesystem::path folder = sourcePath("../shared/recorded");
  if (!std::filesystem::is_directory(folder)) GTEST_SKIP() << "no recorded clouds at " << folder;
  int read = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".pcd") continue;
    const RecordedCloud c = readPcd(entry.path());
    EXPECT_EQ(c.cloud.width, 640) << entry.path();
    EXPECT_EQ(c.cloud.height, 480) << entry.path();
    EXPECT_GT(c.finite_points, 100000u) << entry.path();
    EXPECT_FALSE(c.rgb.empty());
    ++read;
  }
  EXPECT_EQ(read, 3);
}
