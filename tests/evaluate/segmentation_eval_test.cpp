#include <gtest/gtest.h>

#include "pilepick/evaluate/segmentation_eval.h"

using namespace pilepick;

namespace {

// A 20 x 10 image; each object a rectangle.
Rle rect(int x, int y, int w, int h) {
  Mask m(20, 10);
  for (int v = y; v < y + h; ++v)
    for (int u = x; u < x + w; ++u) m.at(u, v) = 1;
  return encodeRle(m);
}

// Two images: image 1 holds a (class 1) and b (class 2); image 2 holds c (class 1,
// 5 % visible).
std::vector<EvalTruth> truths() {
  return {{1, 1, rect(0, 0, 5, 5), 1.0, false}, {1, 2, rect(10, 0, 5, 5), 0.6, false}, {2, 1, rect(2, 2, 6, 6), 0.05, false}};
}

EvalPrediction pred(long image, int cls, float score, const Rle& m) { return {image, cls, score, m}; }

}  // namespace

TEST(SegmentationEval, PerfectPredictions) {
  const auto t = truths();
  const auto r = evaluateSegmentation(t, {pred(1, 1, 0.9f, t[0].mask), pred(1, 2, 0.8f, t[1].mask), pred(2, 1, 0.7f, t[2].mask)});
  EXPECT_EQ(r.predictions, 3);
  EXPECT_DOUBLE_EQ(r.segmentation_accuracy, 1.0);
  EXPECT_DOUBLE_EQ(r.classification_accuracy, 1.0);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
  EXPECT_DOUBLE_EQ(r.ap, 1.0);
  EXPECT_DOUBLE_EQ(r.ap50, 1.0);
  EXPECT_EQ(r.occlusion[0].objects, 1);  // c, 5 % visible
  EXPECT_EQ(r.occlusion[0].found, 1);
  EXPECT_DOUBLE_EQ(r.occlusion[0].mean_iou, 1.0);
}

TEST(SegmentationEval, NoPredictions) {
  const auto r = evaluateSegmentation(truths(), {});
  EXPECT_EQ(r.predictions, 0);
  EXPECT_DOUBLE_EQ(r.segmentation_accuracy, 0.0);
  EXPECT_DOUBLE_EQ(r.recall, 0.0);
  EXPECT_DOUBLE_EQ(r.ap, 0.0);
}

TEST(SegmentationEval, WrongClassIsSegmentedButMisclassified) {
  const auto t = truths();
  const auto r = evaluateSegmentation(t, {pred(1, 1, 0.9f, t[0].mask), pred(1, 1, 0.8f, t[1].mask), pred(2, 1, 0.7f, t[2].mask)});
  EXPECT_DOUBLE_EQ(r.segmentation_accuracy, 1.0);
  EXPECT_DOUBLE_EQ(r.classification_accuracy, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
  // Class 2 is never found: AP 0; class 1 has two truths, one false positive (b) ranked
  // between them: precision 1, 2/3 at recall 0.5, 1 -> interpolated AP = (51 + 50 * 2/3) / 101.
  EXPECT_DOUBLE_EQ(r.class_ap.at(2), 0.0);
  EXPECT_NEAR(r.class_ap.at(1), (51 + 50 * 2.0 / 3.0) / 101, 1e-12);
}

TEST(SegmentationEval, ShiftedMaskFailsBelowHalfOverlap) {
  const auto t = truths();
  // a shifted right by 3 of its 5 columns: IoU = 10 / 40 = 0.25.
  const auto r = evaluateSegmentation(t, {pred(1, 1, 0.9f, rect(3, 0, 5, 5)), pred(1, 2, 0.8f, t[1].mask)});
  EXPECT_EQ(r.predictions, 2);
  EXPECT_DOUBLE_EQ(r.segmentation_accuracy, 0.5);
  EXPECT_DOUBLE_EQ(r.recall, 1.0 / 3.0);
  // Shifted by 1: IoU = 20 / 30 = 0.667, a hit at 0.5 but not at 0.75.
  const auto s = evaluateSegmentation(t, {pred(1, 1, 0.9f, rect(1, 0, 5, 5))});
  EXPECT_DOUBLE_EQ(s.segmentation_accuracy, 1.0);
  EXPECT_DOUBLE_EQ(s.class_ap50.at(1), 51.0 / 101);  // recall 0.5 of class 1's two truths
}

TEST(SegmentationEval, DuplicateDetectionCountsOnce) {
  const auto t = truths();
  const auto r = evaluateSegmentation(t, {pred(1, 1, 0.9f, t[0].mask), pred(1, 1, 0.8f, t[0].mask)});
  EXPECT_EQ(r.predictions, 2);
  EXPECT_EQ(r.correct_segmentations, 1);
  EXPECT_DOUBLE_EQ(r.segmentation_accuracy, 0.5);
  EXPECT_DOUBLE_EQ(r.recall, 1.0 / 3.0);
}

TEST(SegmentationEval, LowScoresAreNotDetectedObjects) {
  const auto t = truths();
  const auto r = evaluateSegmentation(t, {pred(1, 1, 0.2f, t[0].mask)}, 0.3);
  EXPECT_EQ(r.predictions, 0);
  EXPECT_GT(r.class_ap.at(1), 0.0);  // AP ranks every prediction
}
