#include <gtest/gtest.h>

#include "pilepick/core/random.h"
#include "pilepick/core/rle.h"

using namespace pilepick;

TEST(Rle, CountsRunDownTheColumnsStartingWithBackground) {
  // 2 x 3 mask, rows: [1 0 1] / [1 1 0]; column-major: 1 1 | 0 1 | 1 0.
  Mask m(3, 2);
  m.data = {1, 0, 1, 1, 1, 0};
  const Rle r = encodeRle(m);
  EXPECT_EQ(r.counts, (std::vector<std::uint32_t>{0, 2, 1, 2, 1}));
  EXPECT_EQ(rleArea(r), 4u);
  EXPECT_EQ(decodeRle(r).data, m.data);
}

TEST(Rle, CompactStringMatchesCocoOnKnownVectors) {
  // Values worked by hand from pycocotools' rleToString: 5 bits a character plus 48,
  // 0x20 = more follows, 0x10 of the last character = sign; from the fourth count on
  // (index > 2), the difference to the count two before is written.
  EXPECT_EQ(rleCountsToString({3}), "3");
  EXPECT_EQ(rleCountsToString({32}), "P1");
  EXPECT_EQ(rleCountsToString({0, 4}), "04");
  EXPECT_EQ(rleCountsToString({16}), "`0");       // 16 has the sign bit set: needs a second character
  EXPECT_EQ(rleCountsToString({5, 10, 3}), "5:3");
  EXPECT_EQ(rleCountsToString({5, 10, 3, 12}), "5:32");  // 12 - 10 = 2
  EXPECT_EQ(rleCountsToString({5, 10, 3, 1}), "5:3G");   // 1 - 10 = -9 -> 0x17 -> 'G'
  EXPECT_EQ(rleCountsFromString("5:3G"), (std::vector<std::uint32_t>{5, 10, 3, 1}));
  EXPECT_EQ(rleCountsFromString("P1"), (std::vector<std::uint32_t>{32}));
}

TEST(Rle, RandomMasksRoundTripThroughTheString) {
  Rng rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    Mask m(1 + static_cast<int>(rng.below(60)), 1 + static_cast<int>(rng.below(40)));
    const double p = rng.uniform();
    for (auto& v : m.data) v = rng.uniform() < p;
    const Rle r = encodeRle(m);
    EXPECT_EQ(rleCountsFromString(rleCountsToString(r.counts)), r.counts);
    EXPECT_EQ(decodeRle(r).data, m.data);
    EXPECT_EQ(rleArea(r), countPixels(m));
  }
}

TEST(Rle, IntersectionCountsCommonPixels) {
  Mask a(4, 4), b(4, 4);
  for (int v = 0; v < 4; ++v)
    for (int u = 0; u < 4; ++u) {
      a.at(u, v) = u < 2;
      b.at(u, v) = v < 3 && u > 0;
    }
  EXPECT_EQ(rleIntersection(encodeRle(a), encodeRle(b)), 3u);  // column u = 1, rows 0..2
  EXPECT_EQ(rleIntersection(encodeRle(a), encodeRle(a)), 8u);
}

TEST(Rle, MalformedInputIsRefused) {
  EXPECT_THROW(rleCountsFromString("P"), std::invalid_argument);    // "more" with nothing after
  EXPECT_THROW(rleCountsFromString("5:~"), std::invalid_argument);  // outside the alphabet
  EXPECT_THROW(rleCountsFromString("5N"), std::invalid_argument);   // a negative run
  Rle bad{2, 2, {1, 1}};
  EXPECT_THROW(decodeRle(bad), std::invalid_argument);
}
