#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "pilepick/core/pcd_writer.h"

using namespace pilepick;

TEST(PcdWriter, OrganizedBinaryLayout) {
  Image<float> xyz(3, 2, 3, std::nanf(""));
  xyz.at(1, 1, 0) = 0.5f;
  xyz.at(1, 1, 1) = -0.25f;
  xyz.at(1, 1, 2) = 1.0f;
  Image<std::uint8_t> rgb(3, 2, 3, 0);
  rgb.at(1, 1, 0) = 10;
  rgb.at(1, 1, 1) = 20;
  rgb.at(1, 1, 2) = 30;
  const std::string pcd = encodePcd(xyz, &rgb);
  EXPECT_NE(pcd.find("WIDTH 3\nHEIGHT 2\n"), std::string::npos);
  EXPECT_NE(pcd.find("POINTS 6\nDATA binary\n"), std::string::npos);
  const std::size_t body = pcd.find("DATA binary\n") + 12;
  ASSERT_EQ(pcd.size(), body + 6 * 16);
  const char* p = pcd.data() + body + 4 * 16;  // point (u=1, v=1)
  float x;
  std::uint32_t c;
  std::memcpy(&x, p, 4);
  std::memcpy(&c, p + 12, 4);
  EXPECT_EQ(x, 0.5f);
  EXPECT_EQ(c, (10u << 16) | (20u << 8) | 30u);
  float nan_x;
  std::memcpy(&nan_x, pcd.data() + body, 4);
  EXPECT_TRUE(std::isnan(nan_x));
}
