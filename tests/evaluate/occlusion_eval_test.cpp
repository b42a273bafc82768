#include <gtest/gtest.h>

#include "pilepick/evaluate/occlusion_eval.h"

using namespace pilepick;

namespace {

OcclusionGraph graph(int size, std::vector<std::pair<int, int>> edges, std::vector<bool> ambiguous = {}) {
  OcclusionGraph g;
  g.size = size;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    OcclusionEdge e;
    e.occluder = edges[k].first;
    e.occludee = edges[k].second;
    e.ambiguous = k < ambiguous.size() && ambiguous[k];
    g.edges.push_back(e);
  }
  return g;
}

}  // namespace

// Truth: 0 covers 1 (the evidence could not tell the direction), 1 covers 2, 3 covers 2.
// Prediction (its node k stands for true node match[k]): 1 -> 0 (right, the truth being
// either way), 2 -> 1 (backwards), and an unmatched node 3 covering 0 (false).
TEST(OcclusionScore, EdgesCountBackwardsOnlyWhereTheTruthIsAmbiguous) {
  const OcclusionGraph truth = graph(4, {{0, 1}, {1, 2}, {3, 2}}, {true, false, false});
  const OcclusionGraph predicted = graph(4, {{1, 0}, {2, 1}, {3, 0}});
  const OcclusionTally t = scoreOcclusion(predicted, truth, {0, 1, 2, -1});
  EXPECT_EQ(t.images, 1);
  EXPECT_EQ(t.predicted_edges, 3);
  EXPECT_EQ(t.correct_edges, 1);
  EXPECT_EQ(t.true_edges, 3);
  EXPECT_EQ(t.recalled_edges, 1);  // 3 -> 2 involves a true node nothing matched: missed
  // Uncovered in the prediction: node 2 (true 2, covered by 1 and 3: wrong); 3 is unmatched.
  EXPECT_EQ(t.predicted_uncovered, 1);
  EXPECT_EQ(t.correct_uncovered, 0);
  EXPECT_NEAR(t.precision(), 1.0 / 3, 1e-12);
  EXPECT_NEAR(t.recall(), 1.0 / 3, 1e-12);
}

TEST(OcclusionScore, TheTruthItselfScoresPerfectlyAndTalliesAdd) {
  const OcclusionGraph truth = graph(3, {{0, 1}, {1, 2}});
  OcclusionTally t = scoreOcclusion(truth, truth, {0, 1, 2});
  EXPECT_EQ(t.precision(), 1.0);
  EXPECT_EQ(t.recall(), 1.0);
  EXPECT_EQ(t.predicted_uncovered, 1);  // only 0 lies on top
  EXPECT_EQ(t.topAccuracy(), 1.0);
  // A prediction that finds nothing misses every edge but names nothing wrongly.
  const OcclusionTally none = scoreOcclusion(graph(0, {}), truth, {});
  EXPECT_EQ(none.recall(), 0.0);
  EXPECT_EQ(none.precision(), 1.0);
  t += none;
  EXPECT_EQ(t.images, 2);
  EXPECT_EQ(t.true_edges, 4);
  EXPECT_EQ(t.recalled_edges, 2);
}
