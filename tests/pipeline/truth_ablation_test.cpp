#include "pilepick/pipeline/truth_ablation.h"

#include <gtest/gtest.h>

#include "pilepick/core/error.h"

namespace pilepick {
namespace {

Mask rect(int x0, int y0, int x1, int y1) {
  Mask m(8, 8, 1, 0);
  for (int v = y0; v < y1; ++v)
    for (int u = x0; u < x1; ++u) m.at(u, v) = 1;
  return m;
}

// Three objects: 0 on the left half, 1 top right, 2 wholly under 0 (nothing of it seen).
Perception threeObjects() {
  Perception p;
  p.segmenter = "net+true-masks+missed";
  Frame f;
  f.visible = Image<std::uint16_t>(8, 8, 1, 0);
  for (int v = 0; v < 8; ++v)
    for (int u = 0; u < 8; ++u) f.visible.at(u, v) = u < 4 ? 1 : v < 4 ? 2 : 0;
  f.objects = {{"box", 1, rect(0, 0, 4, 8)}, {"can", 2, rect(4, 0, 8, 4)}, {"cup", 3, rect(1, 1, 3, 3)}};
  p.frame = f;
  Instance a;  // object 0, a little short and of the wrong class
  a.class_id = 7;
  a.score = 0.6f;
  a.full = rect(0, 0, 4, 6);
  a.sure = rect(0, 0, 3, 5);
  Instance ghost;  // no object there
  ghost.class_id = 2;
  ghost.full = rect(4, 5, 8, 8);
  p.instances = {a, ghost};
  return p;
}

TEST(TruthAblation, NamesTheAblationsAndNothingElse) {
  EXPECT_TRUE(truthAblationOf("net+true-masks")->true_masks);
  EXPECT_FALSE(truthAblationOf("net+true-masks")->add_missed);
  EXPECT_TRUE(truthAblationOf("net+missed")->add_missed);
  EXPECT_FALSE(truthAblationOf("net+missed")->true_masks);
  EXPECT_TRUE(truthAblationOf("net+true-masks+missed")->true_masks);
  EXPECT_TRUE(truthAblationOf("net+true-masks+missed")->add_missed);
  EXPECT_FALSE(truthAblationOf("net"));
  EXPECT_FALSE(truthAblationOf("oracle"));
  EXPECT_TRUE(runsTheNet("net"));
  EXPECT_TRUE(runsTheNet("net+missed"));
  EXPECT_FALSE(runsTheNet("oracle"));
  EXPECT_FALSE(runsTheNet("network"));
  EXPECT_TRUE(truthAblationOf("net+true-seen")->true_seen);
  EXPECT_FALSE(truthAblationOf("net+true-seen")->true_hidden);
  EXPECT_TRUE(truthAblationOf("net+true-hidden")->true_hidden);
  EXPECT_FALSE(truthAblationOf("net+true-hidden")->true_masks);
  EXPECT_EQ(truthAblationNames(), (std::vector<std::string>{"net+true-masks", "net+missed", "net+true-masks+missed",
                                                            "net+true-seen", "net+true-hidden"}));
  for (const auto& name : truthAblationNames()) EXPECT_TRUE(runsTheNet(name)) << name;
}

TEST(TruthAblation, TrueMasksReplaceTheMatchedMaskOnlyAndKeepTheNetsClass) {
  Perception p = threeObjects();
  applyTruth(p, {true, false});
  ASSERT_EQ(p.instances.size(), 2u);
  EXPECT_EQ(p.instances[0].full.data, p.frame->objects[0].full.data);
  EXPECT_EQ(p.instances[0].box, boundingBox(p.frame->objects[0].full));
  EXPECT_TRUE(p.instances[0].sure.empty());
  EXPECT_EQ(p.instances[0].class_id, 7);
  EXPECT_FLOAT_EQ(p.instances[0].score, 0.6f);
  EXPECT_EQ(p.instances[1].full.data, rect(4, 5, 8, 8).data);  // the ghost stays as the net saw it
  EXPECT_EQ(p.frame_object, (std::vector<int>{0, -1}));
}

TEST(TruthAblation, MissedVisibleObjectsJoinWithTheirTrueMaskAndClass) {
  Perception p = threeObjects();
  applyTruth(p, {false, true});
  ASSERT_EQ(p.instances.size(), 3u);  // object 1 joins; object 2 shows no pixel
  EXPECT_EQ(p.instances[0].full.data, rect(0, 0, 4, 6).data);
  EXPECT_EQ(p.instances[2].class_id, 2);
  EXPECT_EQ(p.instances[2].full.data, p.frame->objects[1].full.data);
  EXPECT_EQ(p.frame_object, (std::vector<int>{0, -1, 1}));
}

// Object 0's detection falls short where 0 itself is seen; object 2's reaches one column
// too far, into pixels where 0 is seen.
Perception withTheHiddenCup() {
  Perception p = threeObjects();
  Instance cup;
  cup.class_id = 3;
  cup.full = rect(1, 1, 4, 3);
  p.instances.push_back(cup);
  return p;
}

TEST(TruthAblation, TrueSeenFixesTheMaskWhereNoOtherObjectIsSeenOnly) {
  Perception p = withTheHiddenCup();
  applyTruth(p, {false, false, true, false});
  EXPECT_EQ(p.frame_object, (std::vector<int>{0, -1, 2}));
  EXPECT_EQ(p.instances[0].full.data, p.frame->objects[0].full.data);  // short where 0 is seen
  EXPECT_EQ(p.instances[0].box, boundingBox(p.frame->objects[0].full));
  // Where the truth took over, it is sure of what it holds.
  EXPECT_EQ(p.instances[0].sure.data, p.frame->objects[0].full.data);
  EXPECT_EQ(p.instances[2].full.data, rect(1, 1, 4, 3).data);  // all of it lies where 0 is seen
  EXPECT_EQ(p.instances[1].full.data, rect(4, 5, 8, 8).data);
}

TEST(TruthAblation, TrueHiddenFixesTheMaskWhereAnotherObjectIsSeenOnly) {
  Perception p = withTheHiddenCup();
  applyTruth(p, {false, false, false, true});
  EXPECT_EQ(p.instances[0].full.data, rect(0, 0, 4, 6).data);  // object 1 is seen nowhere near it
  EXPECT_EQ(p.instances[2].full.data, p.frame->objects[2].full.data);
  EXPECT_EQ(p.instances[2].box, boundingBox(p.frame->objects[2].full));
  EXPECT_TRUE(p.instances[2].sure.empty());  // the net said nothing of its sure part
  EXPECT_EQ(p.instances[2].class_id, 3);
}

TEST(TruthAblation, NeedsTheRenderedFrame) {
  Perception p = threeObjects();
  p.frame.reset();
  EXPECT_THROW(applyTruth(p, {true, true}), InputError);
}

}  // namespace
}  // namespace pilepick
