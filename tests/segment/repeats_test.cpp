#include <gtest/gtest.h>

#include "pilepick/segment/segmenter.h"

using namespace pilepick;

namespace {

Instance square(int x, int y, int side, int class_id, float score) {
  Instance inst;
  inst.class_id = class_id;
  inst.score = score;
  inst.full = Mask(64, 64);
  for (int v = y; v < y + side; ++v)
    for (int u = x; u < x + side; ++u) inst.full.at(u, v) = 1;
  inst.box = boundingBox(inst.full);
  return inst;
}

}  // namespace

TEST(WithoutRepeats, DropsAWeakerEchoOfAKeptMaskWhateverItsClass) {
  // 1 repeats 0 (IoU 0.81, another class); 2 overlaps 0 by IoU 0.33; 3 lies apart.
  const Instances in = {square(0, 0, 20, 1, 0.9f), square(1, 1, 20, 2, 0.8f), square(10, 0, 20, 1, 0.7f),
                        square(40, 40, 10, 3, 0.6f)};
  const Instances out = withoutRepeats(in, 0.7f);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].score, 0.9f);
  EXPECT_EQ(out[1].score, 0.7f);
  EXPECT_EQ(out[2].score, 0.6f);
  EXPECT_EQ(withoutRepeats(in, 1.0f).size(), 4u);  // 1 keeps everything
  EXPECT_EQ(withoutRepeats(in, 0.3f).size(), 2u);  // 2 goes too
}

TEST(WithoutRepeats, EmptyMasksRepeatNothing) {
  Instance empty;
  empty.full = Mask(64, 64);
  const Instances out = withoutRepeats({empty, empty, square(0, 0, 8, 1, 0.5f)}, 0.5f);
  EXPECT_EQ(out.size(), 3u);
}

TEST(WantedFirst, TheWantedClassBeatsOnlyTheUnsureOthersToTheirPixels) {
  // 3 echoes 0 (sure, class 1); 2, of the faint wanted class 3, echoes 1 (unsure, class 2).
  const Instances in = {square(0, 0, 20, 1, 0.4f), square(30, 30, 20, 2, 0.25f), square(31, 31, 20, 3, 0.15f),
                        square(1, 1, 20, 3, 0.12f)};
  const Instances by_score = withoutRepeats(in, 0.7f);
  ASSERT_EQ(by_score.size(), 2u);
  EXPECT_EQ(by_score[1].class_id, 2);
  const Instances wanted = withoutRepeats(wantedFirst(in, 3, 0.3f), 0.7f);
  ASSERT_EQ(wanted.size(), 2u);
  EXPECT_EQ(wanted[0].class_id, 1);  // sure: it still beats the wanted class's echo of it
  EXPECT_EQ(wanted[1].class_id, 3);
  EXPECT_FLOAT_EQ(wanted[1].score, 0.15f);
  EXPECT_EQ(withoutRepeats(wantedFirst(in, 3, 0.2f), 0.7f)[1].class_id, 2);  // 0.25 is sure enough at 0.2
}

TEST(FaintOnTarget, KeepsOnlyNewFaintDetectionsLyingOnTheTarget) {
  // The target, a 30 px bowl, and a neighbour beside it, both kept.
  const Instances kept = {square(10, 10, 30, 1, 0.9f), square(42, 10, 20, 2, 0.6f)};
  const Instances fainter = {
      square(10, 10, 30, 1, 0.9f),   // the target itself: scores too high to be new
      square(20, 20, 12, 3, 0.16f),  // a cup in the bowl: wholly on it
      square(12, 12, 26, 4, 0.12f),  // the bowl's outline seen again under another class (IoU 0.75)
      square(32, 20, 12, 5, 0.11f),  // two thirds on the bowl
      square(2, 50, 8, 6, 0.10f),    // faint, but nowhere near the target
  };
  const Instances on = faintOnTarget(kept, kept[0], fainter, 0.2f, 0.8f, 0.5f);
  ASSERT_EQ(on.size(), 1u);
  EXPECT_EQ(on[0].class_id, 3);
  EXPECT_FLOAT_EQ(on[0].score, 0.16f);
  // Two thirds inside is enough at 0.5; the bowl's echo stays out, whatever the share inside.
  const Instances looser = faintOnTarget(kept, kept[0], fainter, 0.2f, 0.5f, 0.5f);
  ASSERT_EQ(looser.size(), 2u);
  EXPECT_EQ(looser[1].class_id, 5);
  // Nothing scores below 0.1: nothing is new.
  EXPECT_TRUE(faintOnTarget(kept, kept[0], fainter, 0.1f, 0.5f, 0.5f).empty());
}
