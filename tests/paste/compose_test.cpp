// One cut-and-paste image: every paste's full mask holds its visible mask, the visible
// masks and the background partition the image, a paste covered entirely has nothing
// visible, the depth follows the paste order, and the same seed gives the same bytes.
#include <gtest/gtest.h>

#include "pilepick/core/random.h"
#include "pilepick/paste/compose.h"

using namespace pilepick;

namespace {

CutOut disc(const std::string& name, int id, std::uint8_t shade) {
  CutOut c;
  c.class_name = name;
  c.class_id = id;
  c.rgb = Image<std::uint8_t>(60, 40, 3, shade);
  c.mask = Mask(60, 40, 1, 0);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 60; ++x) c.mask.at(x, y) = (x - 30) * (x - 30) / 900.0 + (y - 20) * (y - 20) / 400.0 < 1;
  c.height = 0.03;
  return c;
}

std::vector<Image<std::uint8_t>> backgrounds() {
  Image<std::uint8_t> bg(200, 160, 3);
  for (std::size_t i = 0; i < bg.data.size(); ++i) bg.data[i] = static_cast<std::uint8_t>(i * 7 % 251);
  return {bg};
}

PasteSettings small(Blend blend) {
  PasteSettings s;
  s.width = 160;
  s.height = 120;
  s.per_image = 12;
  s.min_size = 0.3;
  s.max_size = 0.6;
  s.blend = blend;
  return s;
}

}  // namespace

TEST(Compose, VisibleMasksLieInTheFullMasksAndPartitionTheImageWithTheBackground) {
  const std::vector<CutOut> cuts{disc("a", 1, 200), disc("b", 2, 90)};
  for (const Blend blend : {Blend::None, Blend::Gaussian, Blend::Poisson, Blend::Mixed}) {
    Rng rng(5);
    const PastedImage p = composeImage(cuts, backgrounds(), small(blend), rng);
    ASSERT_EQ(p.objects.size(), 12u);
    std::size_t covered = 0;
    for (std::size_t k = 0; k < p.objects.size(); ++k) {
      const Mask& full = p.objects[k].full;
      std::size_t seen = 0;
      for (std::size_t px = 0; px < full.data.size(); ++px) {
        if (p.visible.data[px] == k + 1) {
          EXPECT_TRUE(full.data[px]) << "object " << k << " seen outside its full mask";
          ++seen;
        }
        // What a later paste covers is not seen; what none covers is.
        bool later = false;
        for (std::size_t j = k + 1; j < p.objects.size(); ++j) later = later || p.objects[j].full.data[px];
        if (full.data[px]) EXPECT_EQ(p.visible.data[px] == k + 1, !later);
      }
      covered += countPixels(full) > 0 && seen == 0;
    }
    // Each pixel belongs to one paste or to the background, by construction of the map;
    // the background is what no full mask covers.
    for (std::size_t px = 0; px < p.visible.data.size(); ++px) {
      bool any = false;
      for (const PastedObject& o : p.objects) any = any || o.full.data[px];
      EXPECT_EQ(p.visible.data[px] != 0, any);
    }
    if (blend == Blend::None) EXPECT_GT(covered, 0u) << "twelve large pastes on a small image: some must be covered";
  }
}

TEST(Compose, DepthRisesWithEveryPasteOnTop) {
  Rng rng(9);
  PasteSettings s = small(Blend::None);
  const PastedImage p = composeImage({disc("a", 1, 200)}, backgrounds(), s, rng);
  for (std::size_t px = 0; px < p.depth.data.size(); ++px) {
    if (p.visible.data[px] == 0) {
      EXPECT_FLOAT_EQ(p.depth.data[px], static_cast<float>(s.table_distance));
      continue;
    }
    const PastedObject& top = p.objects[p.visible.data[px] - 1];
    EXPECT_NEAR(p.depth.data[px], s.table_distance - top.top, 1e-6);
  }
  // Each paste lies on the highest one below it.
  for (std::size_t k = 0; k < p.objects.size(); ++k) {
    double below = 0;
    for (std::size_t j = 0; j < k; ++j) {
      bool overlap = false;
      for (std::size_t px = 0; px < p.objects[k].full.data.size() && !overlap; ++px)
        overlap = p.objects[k].full.data[px] && p.objects[j].full.data[px];
      if (overlap) below = std::max(below, p.objects[j].top);
    }
    EXPECT_NEAR(p.objects[k].top, below + 0.03, 1e-6) << k;
  }
}

TEST(Compose, TheSameSeedGivesTheSameBytes) {
  const std::vector<CutOut> cuts{disc("a", 1, 200), disc("b", 2, 90)};
  Rng one(11), two(11), other(12);
  const PastedImage a = composeImage(cuts, backgrounds(), small(Blend::Mixed), one);
  const PastedImage b = composeImage(cuts, backgrounds(), small(Blend::Mixed), two);
  const PastedImage c = composeImage(cuts, backgrounds(), small(Blend::Mixed), other);
  EXPECT_EQ(a.rgb.data, b.rgb.data);
  EXPECT_EQ(a.visible.data, b.visible.data);
  EXPECT_NE(a.rgb.data, c.rgb.data);
}
