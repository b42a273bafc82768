// Decision-evaluation configs (configs/eval/*.yaml): what they read, and bad values
// refused with one line naming the field.
#include <gtest/gtest.h>

#include "load_error.h"
#include "pilepick/config/decision_eval_config.h"

using namespace pilepick;
using pilepick::testing::TempDir;

namespace {

const std::vector<std::string> kClasses{"bowl", "cup", "soda_can"};
const std::vector<std::string> kSegmenters{"oracle", "net"};

std::string errorOf(const std::string& text) {
  return pilepick::testing::loadError("e.yaml", text, [](const std::string& path) {
    return loadDecisionEvalConfig(path, kClasses, kSegmenters);
  });
}

}  // namespace

TEST(DecisionEvalConfig, ValuesAreRead) {
  TempDir dir;
  const DecisionEvalConfig c = loadDecisionEvalConfig(
      dir.write("e.yaml",
                "name: x\npiles: 7\nfirst_pile: 3\nobjects: 5\nclasses: [cup, bowl]\nseed: 9\nsegmenters: [net, oracle]\n"
                "score: 0.25\nwanted_score: 0.1\non_target_score: 0.15\nblocking_models: {net: judge.json}\n"),
      kClasses, kSegmenters);
  EXPECT_EQ(c.name, "x");
  EXPECT_EQ(c.piles, 7);
  EXPECT_EQ(c.first_pile, 3);
  EXPECT_EQ(c.objects, 5);
  EXPECT_EQ(c.classes, (std::vector<std::string>{"cup", "bowl"}));
  EXPECT_EQ(c.seed, 9u);
  EXPECT_EQ(c.segmenters, (std::vector<std::string>{"net", "oracle"}));
  ASSERT_TRUE(c.score_threshold);
  EXPECT_DOUBLE_EQ(*c.score_threshold, 0.25);
  ASSERT_TRUE(c.wanted_score);
  EXPECT_DOUBLE_EQ(*c.wanted_score, 0.1);
  ASSERT_TRUE(c.on_target_score);
  EXPECT_DOUBLE_EQ(*c.on_target_score, 0.15);
  EXPECT_EQ(c.blocking_models.at("net"), "judge.json");
}

// Perception's settings left out stay unset, so the run takes perception's own defaults.
TEST(DecisionEvalConfig, AbsentKeysTakeEveryClassTheOracleAndPerceptionsSettings) {
  TempDir dir;
  const DecisionEvalConfig c = loadDecisionEvalConfig(dir.write("e.yaml", "name: x\n"), kClasses, kSegmenters);
  EXPECT_EQ(c.classes, kClasses);
  EXPECT_EQ(c.segmenters, (std::vector<std::string>{"oracle"}));
  EXPECT_EQ(c.first_pile, 0);
  EXPECT_TRUE(c.model.empty());
  EXPECT_FALSE(c.score_threshold);
  EXPECT_FALSE(c.mask_threshold);
  EXPECT_FALSE(c.seen_threshold);
  EXPECT_FALSE(c.wanted_score);
  EXPECT_FALSE(c.second_look_below);
  EXPECT_FALSE(c.on_target_score);
  EXPECT_TRUE(c.blocking_models.empty());
  EXPECT_FALSE(c.noise.enabled);
  EXPECT_EQ(c.gripper, "configs/gripper.yaml");
}

TEST(DecisionEvalConfig, TheNoiseBlockTurnsTheCamerasNoiseOn) {
  TempDir dir;
  const DecisionEvalConfig c = loadDecisionEvalConfig(
      dir.write("e.yaml", "name: x\nnoise: {axial_a: 0.002, lateral_px: 1.5}\ngripper: hands/jaws.yaml\n"), kClasses, kSegmenters);
  EXPECT_TRUE(c.noise.enabled);
  EXPECT_DOUBLE_EQ(c.noise.axial_a, 0.002);
  EXPECT_DOUBLE_EQ(c.noise.lateral_px, 1.5);
  EXPECT_DOUBLE_EQ(c.noise.axial_b, DepthNoise{}.axial_b);
  EXPECT_EQ(c.gripper, "hands/jaws.yaml");
}

TEST(DecisionEvalConfig, ArrangementsAreSharesOfThePile) {
  TempDir dir;
  const DecisionEvalConfig c = loadDecisionEvalConfig(
      dir.write("e.yaml", "name: x\narrangements: {upright: 0.2, nested: 0.1}\n"), kClasses, kSegmenters);
  EXPECT_DOUBLE_EQ(c.arrangements.upright, 0.2);
  EXPECT_DOUBLE_EQ(c.arrangements.nested, 0.1);
  EXPECT_DOUBLE_EQ(c.arrangements.stacked, 0);
  EXPECT_TRUE(c.arrangements.any());
  EXPECT_FALSE(loadDecisionEvalConfig(dir.write("f.yaml", "name: x\n"), kClasses, kSegmenters).arrangements.any());
}

TEST(DecisionEvalConfig, BadValuesNameTheField) {
  EXPECT_EQ(errorOf("name: x\npiles: 0\n"), "e.yaml: piles: must be in 1..100000");
  EXPECT_EQ(errorOf("name: x\nfirst_pile: -1\n"), "e.yaml: first_pile: must be in 0..100000");
  EXPECT_EQ(errorOf("name: x\nclasses: [cup, teapot]\n"),
            "e.yaml: classes[1]: unknown class 'teapot' (known: bowl, cup, soda_can)");
  EXPECT_EQ(errorOf("name: x\nsegmenters: [net, magic]\n"),
            "e.yaml: segmenters[1]: unknown segmenter 'magic' (known: oracle, net)");
  EXPECT_EQ(errorOf("name: x\nsegmenters: [net, net]\n"), "e.yaml: segmenters[1]: segmenter 'net' listed twice");
  EXPECT_EQ(errorOf("name: x\nblocking_models: {cluster: j.json}\n"), "e.yaml: blocking_models.cluster: unknown key");
  EXPECT_EQ(errorOf("name: x\nscore: 1.5\n").substr(0, 25), "e.yaml: score: must be in");
  EXPECT_EQ(errorOf("piles: 3\n"), "e.yaml: name: missing");
  EXPECT_EQ(errorOf("name: x\narrangements: {upright: 0.7, nested: 0.5}\n"),
            "e.yaml: arrangements: the shares add up to more than 1");
  EXPECT_EQ(errorOf("name: x\narrangements: {upright: 1.5}\n").substr(0, 41), "e.yaml: arrangements.upright: must be in ");
  EXPECT_EQ(errorOf("name: x\narrangements: {lying: 0.1}\n"), "e.yaml: arrangements.lying: unknown key");
}
