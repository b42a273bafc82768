// The evaluation reports' JSON: valid whatever a run is named, with the counts they come from.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pilepick/evaluate/decision_eval.h"
#include "pilepick/evaluate/occlusion_eval.h"

using namespace pilepick;
// Ordered, so the test sees the keys in the order the file has them.
using json = nlohmann::ordered_json;

namespace {

// A run name as a config or a command line may give it: quotes, a backslash, a line break.
const std::string kAwkward = "net \"v2\" C:\\models\\pick.pt\n";

}  // namespace

TEST(ReportJson, OcclusionRunsOfAnyNameAreValidJsonInTheirOrder) {
  OcclusionTally t;
  t.images = 3;
  t.predicted_edges = 4;
  t.correct_edges = 3;
  const json j = json::parse(occlusionJson({{kAwkward, t}, {"oracle", OcclusionTally{}}}));
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["run"], kAwkward);
  EXPECT_EQ(j[0]["images"], 3);
  EXPECT_DOUBLE_EQ(j[0]["edge_precision"].get<double>(), 0.75);
  EXPECT_EQ(j[1]["run"], "oracle");
  EXPECT_EQ(j[0].begin().key(), "run");  // the name first, then the rates
}

TEST(ReportJson, DecisionRunsOfAnyNameAreValidJsonWithTheirCounts) {
  DecisionTally t;
  t.piles = 4;
  t.correct_pick = 3;
  const json j = json::parse(decisionJson({{kAwkward, t}}));
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["segmenter"], kAwkward);
  EXPECT_EQ(j[0].begin().key(), "segmenter");
  EXPECT_DOUBLE_EQ(j[0]["correct_object_to_pick"].get<double>(), 0.75);
  EXPECT_EQ(j[0]["counts"]["correct_pick"], 3);
  EXPECT_TRUE(json::parse(decisionJson({})).empty());
}
