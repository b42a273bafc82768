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
