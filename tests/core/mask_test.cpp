#include <gtest/gtest.h>

#include "pilepick/core/mask.h"

using namespace pilepick;

TEST(Mask, CountAndBoxOfARectangle) {
  Mask m(10, 8);
  for (int v = 2; v < 5; ++v)
    for (int u = 3; u < 7; ++u) m.at(u, v) = 1;
  EXPECT_EQ(countPixels(m), 12u);
  EXPECT_EQ(boundingBox(m), (PixelBox{3, 2, 4, 3}));
}

TEST(Mask, EmptyMaskHasBopEmptyBox) {
  EXPECT_EQ(boundingBox(Mask(4, 4)), (PixelBox{-1, -1, 0, 0}));
}

TEST(Mask, SubsetAndLabels) {
  Image<std::uint16_t> labels(3, 1);
  labels.data = {0, 2, 2};
  const Mask two = maskOfLabel(labels, 2);
  EXPECT_EQ(countPixels(two), 2u);
  Mask all(3, 1, 1, 1);
  EXPECT_TRUE(isSubset(two, all));
  EXPECT_FALSE(isSubset(all, two));
  EXPECT_THROW(isSubset(two, Mask(2, 2)), std::invalid_argument);
}
