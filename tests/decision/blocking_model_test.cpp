// The learned blocking judge: its arithmetic, its fit, and how the blocking relation obeys it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "pile_builder.h"
#include "pilepick/decision/blocking.h"
#include "pilepick/decision/blocking_model.h"
#include "pilepick/decision/decision_maker.h"
#include "pilepick/decision/grasp_estimator.h"
#include "pilepick/decision/grasp_ways.h"
#include "pilepick/decision/shape_fit.h"
#include "pilepick/decision/likely_picks.h"
#include "pilepick/scene/shapes.h"

using namespace pilepick;
using namespace pilepick::testing;

namespace {

// Logistic regression over the pair features that answers `logit` for every pair: zero
// weights, only the bias.
BlockingModel constantJudge(double logit) {
  const auto n = static_cast<Eigen::Index>(blockingFeatureNames().size());
  return BlockingModel(blockingFeatureNames(), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Ones(n), Eigen::MatrixXd(0, n),
                       Eigen::VectorXd(), Eigen::VectorXd::Zero(n), logit);
}

// A judge that believes occlusion edges only: P = 0.95 with an edge, 0.05 without.
BlockingModel occlusionJudge() {
  const auto n = static_cast<Eigen::Index>(blockingFeatureNames().size());
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  w[0] = 2 * std::log(19.0);  // feature 0: the occlusion edge
  return BlockingModel(blockingFeatureNames(), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Ones(n), Eigen::MatrixXd(0, n),
                       Eigen::VectorXd(), w, -std::log(19.0));
}

// tuna (2) on mint (1) on the sponge (0), the target.
Segments chainOfThree() {
  Segments segs{boxSegment(12, "sponge", {0.0, 0.0}, 0.10, 0.04, 0, 0.03), boxSegment(8, "mint_box", {0.05, 0.0}, 0.08, 0.05, 0.03, 0.06),
                boxSegment(4, "tuna_can", {0.10, 0.0}, 0.04, 0.04, 0.06, 0.09)};
  hideUnder(segs[1], segs[2]);
  hideUnder(segs[0], segs[1]);
  return segs;
}

// Two features; the label is whether a noisy line through them is crossed, plus a
// circle the line cannot draw (so a hidden layer has something to learn).
void twoFeatureData(Eigen::MatrixXd& x, Eigen::VectorXd& y, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  x.resize(n, 2);
  y.resize(n);
  for (int i = 0; i < n; ++i) {
    x(i, 0) = 5 + 3 * u(rng);
    x(i, 1) = 0.01 * u(rng);
    const double a = (x(i, 0) - 5) / 3, b = x(i, 1) / 0.01;
    y[i] = a * a + b * b < 0.5 ? 1 : 0;
  }
}

// Training rows of `seed` and unseen rows of the next seed.
struct TwoFeatureSets {
  Eigen::MatrixXd x, xt;
  Eigen::VectorXd y, yt;
};
TwoFeatureSets twoFeatureSets(int n, int unseen, unsigned seed) {
  TwoFeatureSets d;
  twoFeatureData(d.x, d.y, n, seed);
  twoFeatureData(d.xt, d.yt, unseen, seed + 1);
  return d;
}

BlockingFit perceptronFit(int hidden, int iterations) {
  BlockingFit fit;
  fit.hidden = hidden;
  fit.iterations = iterations;
  return fit;
}

double accuracy(const BlockingModel& m, const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  int right = 0;
  for (Eigen::Index i = 0; i < x.rows(); ++i) right += (m.probability({x(i, 0), x(i, 1)}) >= 0.5) == (y[i] > 0.5);
  return double(right) / x.rows();
}

// Feature `name` of the candidate pair blocker -> blocked.
double featureOf(const Segments& segs, const OcclusionGraph& graph, const BlockingParams& p, int blocker, int blocked,
                 const std::string& name) {
  const auto& names = blockingFeatureNames();
  const auto k = std::find(names.begin(), names.end(), name) - names.begin();
  EXPECT_LT(k, static_cast<long>(names.size())) << name;
  for (const auto& pair : blockingCandidates(segs, graph, p))
    if (pair.blocker == blocker && pair.blocked == blocked) return pair.features[k];
  ADD_FAILURE() << "no pair " << blocker << " -> " << blocked;
  return -1.0;
}

}  // namespace

TEST(BlockingModel, LogisticRegressionIsTheSigmoidOfTheStandardisedDotProduct) {
  Eigen::VectorXd mean(2), scale(2), w(2);
  mean << 1, 10;
  scale << 2, 5;
  w << 0.5, -1;
  const BlockingModel m({"a", "b"}, mean, scale, Eigen::MatrixXd(0, 2), Eigen::VectorXd(), w, 0.25);
  const double z = 0.5 * (3 - 1) / 2 - 1 * (20 - 10) / 5.0 + 0.25;
  EXPECT_NEAR(m.probability({3, 20}), 1 / (1 + std::exp(-z)), 1e-12);
  EXPECT_THROW(m.probability({3}), std::invalid_argument);
  EXPECT_THROW(BlockingModel({"a"}, mean, scale, Eigen::MatrixXd(0, 2), Eigen::VectorXd(), w, 0), std::invalid_argument);
  scale[1] = 0;
  EXPECT_THROW(BlockingModel({"a", "b"}, mean, scale, Eigen::MatrixXd(0, 2), Eigen::VectorXd(), w, 0), std::invalid_argument);
}

TEST(BlockingModel, AModelOnFewerFeaturesPicksItsOwnByName) {
  Eigen::VectorXd mean(2), scale(2), w(2);
  mean << 1, 10;
  scale << 2, 5;
  w << 0.5, -1;
  BlockingModel m({"a", "b"}, mean, scale, Eigen::MatrixXd(0, 2), Eigen::VectorXd(), w, 0.25);
  const double before = m.probability({3, 20});
  m.readFrom({"c", "b", "x", "a"});
  EXPECT_DOUBLE_EQ(m.probability({-7, 20, 99, 3}), before);
  EXPECT_NE(m.probability({-7, 3, 99, 20}), before);
  EXPECT_THROW(m.probability({3, 20}), std::invalid_argument);
  try {
    m.readFrom({"a", "c"});
    ADD_FAILURE() << "a missing feature was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("feature b"), std::string::npos) << e.what();
  }
}

TEST(BlockingModel, FitLearnsWhatALineCannotAndUnseenDataAgrees) {
  const auto [x, xt, y, yt] = twoFeatureSets(800, 400, 1);
  BlockingFit fit = perceptronFit(8, 1500);
  fit.learning_rate = 0.05;
  const BlockingModel mlp = fitBlockingModel({"a", "b"}, x, y, fit);
  EXPECT_GT(accuracy(mlp, xt, yt), 0.93);
  // A disc is not linearly separable: logistic regression does no better than the majority.
  fit.hidden = 0;
  const BlockingModel line = fitBlockingModel({"a", "b"}, x, y, fit);
  const double majority = std::max(yt.mean(), 1 - yt.mean());
  EXPECT_LT(accuracy(line, xt, yt), majority + 0.05);
}

TEST(BlockingModel, FitIsDeterministicForASeed) {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
  twoFeatureData(x, y, 200, 3);
  BlockingFit fit;
  fit.iterations = 200;
  const BlockingModel a = fitBlockingModel({"a", "b"}, x, y, fit), b = fitBlockingModel({"a", "b"}, x, y, fit);
  ASSERT_EQ(a.members().size(), 1u);
  EXPECT_EQ(a.members()[0].w1, b.members()[0].w1);
  EXPECT_EQ(a.members()[0].w2, b.members()[0].w2);
  EXPECT_EQ(a.members()[0].b2, b.members()[0].b2);
  fit.seed = 2;
  EXPECT_NE(fitBlockingModel({"a", "b"}, x, y, fit).members()[0].w1, a.members()[0].w1);
}

TEST(BlockingModel, AJudgeOfSeveralPerceptronsAveragesThemWhateverTheThreads) {
  const auto [x, xt, y, yt] = twoFeatureSets(300, 50, 4);
  BlockingFit fit = perceptronFit(4, 300);
  fit.members = 3;
  fit.threads = 1;
  const BlockingModel one_thread = fitBlockingModel({"a", "b"}, x, y, fit);
  fit.threads = 3;
  const BlockingModel three = fitBlockingModel({"a", "b"}, x, y, fit);
  ASSERT_EQ(three.members().size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(three.members()[k].w1, one_thread.members()[k].w1) << k;
  // Member k is the perceptron of seed + k alone.
  fit.members = 1;
  fit.seed = 3;
  const BlockingModel third = fitBlockingModel({"a", "b"}, x, y, fit);
  EXPECT_EQ(third.members()[0].w1, three.members()[2].w1);
  EXPECT_NE(three.members()[0].w1, three.members()[1].w1);
  for (Eigen::Index r = 0; r < xt.rows(); ++r) {
    const std::vector<double> row{xt(r, 0), xt(r, 1)};
    double mean = 0;
    for (const auto& m : three.members())
      mean += BlockingModel({"a", "b"}, three.mean(), three.scale(), m.w1, m.b1, m.w2, m.b2).probability(row) / 3;
    EXPECT_NEAR(three.probability(row), mean, 1e-12);
  }
  fit.members = 0;
  EXPECT_THROW(fitBlockingModel({"a", "b"}, x, y, fit), std::invalid_argument);
  EXPECT_THROW(BlockingModel({"a", "b"}, three.mean(), three.scale(), std::vector<BlockingPerceptron>{}), std::invalid_argument);
}

BlockingFit treesFit(int trees, int depth) {
  BlockingFit fit;
  BoostingFit boosting;
  boosting.trees = trees;
  boosting.depth = depth;
  fit.boosting = boosting;
  return fit;
}

TEST(BlockingModel, BoostedTreesLearnWhatALineCannotAndUnseenDataAgrees) {
  const auto [x, xt, y, yt] = twoFeatureSets(800, 400, 1);
  const BlockingModel trees = fitBlockingModel({"a", "b"}, x, y, treesFit(200, 3));
  ASSERT_NE(trees.trees(), nullptr);
  EXPECT_TRUE(trees.members().empty());
  EXPECT_EQ(trees.trees()->trees.size(), 200u);
  EXPECT_GT(accuracy(trees, xt, yt), 0.93);
  // One tree of one split can only cut one input once: no better than the majority on a disc.
  BlockingFit stump = treesFit(1, 1);
  stump.boosting->learning_rate = 1;
  const BlockingModel one = fitBlockingModel({"a", "b"}, x, y, stump);
  EXPECT_LT(accuracy(one, xt, yt), std::max(yt.mean(), 1 - yt.mean()) + 0.05);
}

TEST(BlockingModel, ATreeCutsAStepBetweenTheValuesOnEitherSide) {
  // Blocks exactly when the gap is over 2 mm; the gaps come in whole tenths of a millimetre.
  Eigen::MatrixXd x(101, 1);
  Eigen::VectorXd y(101);
  for (int i = 0; i <= 100; ++i) {
    x(i, 0) = 0.1 * i;
    y[i] = x(i, 0) > 2.05 ? 1 : 0;
  }
  const BoostedTrees t = fitBoostedTrees(x, y, treesFit(1, 1).boosting.value());
  ASSERT_EQ(t.trees.size(), 1u);
  ASSERT_EQ(t.trees[0].size(), 3u);
  EXPECT_EQ(t.trees[0][0].feature, 0);
  EXPECT_NEAR(t.trees[0][0].threshold, 2.05, 1e-9);
  Eigen::VectorXd v(1);
  v[0] = 2.0;
  const double below = t.logit(v);
  v[0] = 2.1;
  EXPECT_GT(t.logit(v), below);
}

TEST(BlockingModel, BoostedTreesAreTheSameForASeedWhateverTheThreads) {
  const auto [x, xt, y, yt] = twoFeatureSets(300, 50, 4);
  BlockingFit fit = treesFit(40, 3);
  fit.boosting->row_share = 0.7;
  fit.threads = 1;
  const BlockingModel one_thread = fitBlockingModel({"a", "b"}, x, y, fit);
  fit.threads = 3;
  const BlockingModel three = fitBlockingModel({"a", "b"}, x, y, fit);
  fit.boosting->seed = 2;
  const BlockingModel other = fitBlockingModel({"a", "b"}, x, y, fit);
  bool differs = false;
  for (Eigen::Index r = 0; r < xt.rows(); ++r) {
    const std::vector<double> row{xt(r, 0), xt(r, 1)};
    EXPECT_EQ(three.probability(row), one_thread.probability(row)) << r;
    differs = differs || other.probability(row) != three.probability(row);
  }
  EXPECT_TRUE(differs) << "another seed draws other rows";
}

TEST(BlockingModel, TreesThatReadPastTheirInputsOrLoopAreRejected) {
  BoostedTrees t;
  t.trees.push_back({{0, 0.5, 1, 2, 0}, {-1, 0, -1, -1, 1}, {-1, 0, -1, -1, -1}});
  EXPECT_NO_THROW(t.check(1));
  EXPECT_THROW(t.check(0), std::invalid_argument);
  t.trees[0][0].left = 0;  // a loop back to the root
  EXPECT_THROW(t.check(1), std::invalid_argument);
  t.trees[0][0].left = 3;  // past the tree
  EXPECT_THROW(t.check(1), std::invalid_argument);
  t.trees[0][0].left = 1;
  t.trees[0][1].value = std::nan("");
  EXPECT_THROW(t.check(1), std::invalid_argument);
  t.trees[0][1].value = 1;
  EXPECT_THROW(BlockingModel({"a", "b"}, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1), t), std::invalid_argument);
  const BlockingModel m({"a"}, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1) * 2, t);
  // Standardised 0.8 / 2 = 0.4 goes left, 1.2 / 2 = 0.6 right.
  EXPECT_NEAR(m.probability({0.8}), 1 / (1 + std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(m.probability({1.2}), 1 / (1 + std::exp(1.0)), 1e-12);
}

TEST(BlockingModel, FitRejectsInputItCannotLearnFrom) {
  Eigen::MatrixXd x(3, 2);
  x << 1, 2, 3, 4, 5, 6;
  EXPECT_THROW(fitBlockingModel({"a", "b"}, Eigen::MatrixXd(0, 2), Eigen::VectorXd(), {}), std::invalid_argument);
  EXPECT_THROW(fitBlockingModel({"a"}, x, Eigen::Vector3d(0, 1, 0), {}), std::invalid_argument);
  EXPECT_THROW(fitBlockingModel({"a", "b"}, x, Eigen::Vector3d(1, 1, 1), {}), std::invalid_argument);
}

TEST(BlockingModel, EveryCandidatePairCarriesOneValuePerFeature) {
  // The target under one box, beside a taller one that hides its side in the image.
  Segments segs{boxSegment(1, "target", {0, 0}, 0.10, 0.04, 0, 0.03), boxSegment(2, "on top", {0.02, 0}, 0.05, 0.03, 0.03, 0.06),
                boxSegment(3, "beside", {0, 0.045}, 0.05, 0.04, 0, 0.12), boxSegment(4, "far", {0.3, 0.3}, 0.05, 0.04, 0, 0.12)};
  const OcclusionGraph graph{4, {edge(1, 0), edge(2, 0)}};
  std::vector<BlockingPair> pairs;
  for (const auto& p : blockingCandidates(segs, graph)) {
    ASSERT_EQ(p.features.size(), blockingFeatureNames().size());
    for (const double f : p.features) EXPECT_TRUE(std::isfinite(f));
    EXPECT_NE(p.blocker, 3);  // the far box touches nothing
    EXPECT_NE(p.blocked, 3);
    if (p.blocked == 0) pairs.push_back(p);
  }
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].blocker, 1);
  EXPECT_EQ(pairs[1].blocker, 2);
  // The box on top has its points over the target; the one beside has none.
  const auto over = std::find(blockingFeatureNames().begin(), blockingFeatureNames().end(), "log_over_points") -
                    blockingFeatureNames().begin();
  EXPECT_GT(pairs[0].features[over], 0);
  EXPECT_EQ(pairs[1].features[over], 0);
}

// A judge finds its inputs by name: two measurements of one name would feed it the first
// one's value for both.
TEST(BlockingModel, EveryPairAndPickFeatureHasANameOfItsOwn) {
  for (const auto* names : {&blockingFeatureNames(), &pickFeatureNames()}) {
    std::vector<std::string> sorted = *names;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
    for (const auto& n : sorted) EXPECT_FALSE(n.empty());
  }
}

TEST(BlockingModel, PairFeaturesTellWhatEachObjectIsAndHowHighItsSurfaceLies) {
  // A box resting on the target, and a taller one standing beside it.
  Segments segs{boxSegment(1, "target", {0, 0}, 0.10, 0.04, 0, 0.03), boxSegment(2, "on top", {0.02, 0}, 0.05, 0.03, 0.03, 0.06),
                boxSegment(3, "beside", {0, 0.045}, 0.05, 0.04, 0, 0.12)};
  const OcclusionGraph graph{3, {edge(1, 0), edge(2, 0)}};
  BlockingParams params;
  params.class_size = {{1, {0.10, 0.03, 0.04}}, {2, {0.06, 0.05, 0.03}}};
  const auto& names = blockingFeatureNames();
  auto into = [&](int blocker, const BlockingParams& p) {
    for (const auto& pair : blockingCandidates(segs, graph, p))
      if (pair.blocker == blocker && pair.blocked == 0) return pair.features;
    ADD_FAILURE() << "no pair " << blocker << " -> 0";
    return std::vector<double>(names.size(), 0.0);
  };
  auto at = [&](const std::vector<double>& f, const std::string& name) {
    const auto k = std::find(names.begin(), names.end(), name);
    EXPECT_NE(k, names.end()) << name;
    return k == names.end() ? 0.0 : f[k - names.begin()];
  };
  const std::vector<double> on = into(1, params), beside = into(2, params);
  // The classes' sizes, shortest first; the third class is not listed.
  EXPECT_DOUBLE_EQ(at(on, "blocked_class_side_0"), 0.03);
  EXPECT_DOUBLE_EQ(at(on, "blocked_class_side_1"), 0.04);
  EXPECT_DOUBLE_EQ(at(on, "blocked_class_side_2"), 0.10);
  EXPECT_DOUBLE_EQ(at(on, "blocker_class_side_0"), 0.03);
  EXPECT_DOUBLE_EQ(at(on, "blocker_class_side_2"), 0.06);
  EXPECT_EQ(at(on, "class_sides_known"), 1.0);
  EXPECT_EQ(at(beside, "blocker_class_side_2"), 0.0);
  EXPECT_EQ(at(beside, "class_sides_known"), 0.0);
  EXPECT_EQ(at(into(1, BlockingParams{}), "blocked_class_side_2"), 0.0);
  // The box on top is seen no lower than the target's top; the one beside stands on the floor.
  EXPECT_NEAR(at(on, "blocker_lowest_above_blocked_top"), 0.03, 1e-6);
  EXPECT_NEAR(at(beside, "blocker_lowest_above_blocked_top"), 0.09, 1e-6);
  EXPECT_NEAR(at(on, "blocker_standing"), 0.03, 1e-6);
  EXPECT_NEAR(at(beside, "blocker_standing"), 0.12, 1e-6);
  EXPECT_NEAR(at(on, "blocked_standing"), 0.03, 1e-6);
  // Its points over the target all rise by its thickness.
  EXPECT_NEAR(at(on, "over_rise_low"), 0.03, 1e-6);
  EXPECT_NEAR(at(on, "over_rise_high"), 0.03, 1e-6);
}

TEST(BlockingModel, PairFeaturesTellWhoIsInTheWayOfWhoseGrasps) {
  // A box resting across the target's middle stops the target's fingers; the box on top
  // is free to take. A far box is in nobody's way.
  Segments segs{boxSegment(1, "target", {0, 0}, 0.10, 0.04, 0, 0.03), boxSegment(2, "on top", {0.0, 0}, 0.03, 0.08, 0.03, 0.06),
                boxSegment(3, "far", {0.3, 0.3}, 0.05, 0.04, 0, 0.05)};
  const OcclusionGraph graph{3, {edge(1, 0)}};
  BoxOccupancy occ;
  occ.addSegments(segs);
  const GraspWays ways = graspWays(segs, GraspEstimator(), occ);
  ASSERT_EQ(ways.graspable.size(), 3u);
  EXPECT_GT(ways.in_way[0][1], 0.0);
  EXPECT_LE(ways.in_way[0][1], 1.0);
  EXPECT_EQ(ways.in_way[0][2], 0.0);
  EXPECT_EQ(ways.in_way[2][0] + ways.in_way[2][1], 0.0);
  EXPECT_TRUE(ways.graspable[1]);
  auto at = [&](const BlockingParams& p, const std::string& name) { return featureOf(segs, graph, p, 1, 0, name); };
  BlockingParams with;
  with.grasp_ways = &ways;
  EXPECT_EQ(at(with, "grasp_ways_known"), 1.0);
  EXPECT_DOUBLE_EQ(at(with, "blocker_in_way_of_blocked_grasps"), ways.in_way[0][1]);
  EXPECT_DOUBLE_EQ(at(with, "blocked_in_way_of_blocker_grasps"), ways.in_way[1][0]);
  EXPECT_EQ(at(with, "blocked_graspable"), ways.graspable[0] ? 1.0 : 0.0);
  EXPECT_EQ(at(with, "blocker_graspable"), 1.0);
  // Without them every such feature is zero, and says it is not known.
  for (const char* name : {"grasp_ways_known", "blocker_in_way_of_blocked_grasps", "blocker_graspable"})
    EXPECT_EQ(at(BlockingParams{}, name), 0.0) << name;
}

// A long box leaning onto the end of the target: its seen part and full box stop 3 cm short
// of the target's, and no mask overlaps, but the class shapes fitted to both meet.
TEST(BlockingModel, FittedShapesThatMeetMakeACandidateWhereMasksAndBoxesDoNot) {
  Segments segs{boxSegment(1, "target", {0, 0}, 0.10, 0.04, 0, 0.03), boxSegment(2, "leaning", {0.11, 0}, 0.06, 0.04, 0.03, 0.06)};
  const OcclusionGraph graph{2, {}};
  ShapeFits fits;
  fits.fits.resize(2);
  for (auto& f : fits.fits) f.fitted = true;
  fits.blockers = fits.clear_blockers = {{}, {}};
  fits.fits[0].mesh = transformed(shapes::box(0.10, 0.04, 0.03), Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.015)));
  auto candidates = [&](double leaning_from) {
    // The leaning box's shape from x = leaning_from to its seen end at 0.14.
    const double length = 0.14 - leaning_from;
    fits.fits[1].mesh = transformed(shapes::box(length, 0.04, 0.03),
                                    Eigen::Isometry3d(Eigen::Translation3d(leaning_from + 0.5 * length, 0, 0.045)));
    fits.heights = {shapeHeights(fits.fits[0].mesh), shapeHeights(fits.fits[1].mesh)};
    BlockingParams p;
    p.shape_fits = &fits;
    std::vector<std::pair<int, int>> out;
    for (const auto& pair : blockingCandidates(segs, graph, p)) out.push_back({pair.blocker, pair.blocked});
    return out;
  };
  EXPECT_TRUE(blockingCandidates(segs, graph, BlockingParams{}).empty());
  // Its shape reaches 5 mm over the target's end: a candidate, only that way round (the
  // target's shape is nowhere above the leaning one's).
  EXPECT_EQ(candidates(0.045), (std::vector<std::pair<int, int>>{{1, 0}}));
  // Beside it, a centimetre short of the end at the target's top height: still a candidate.
  EXPECT_EQ(candidates(0.06), (std::vector<std::pair<int, int>>{{1, 0}}));
  // Three centimetres short: the two do not touch.
  EXPECT_TRUE(candidates(0.08).empty());
}

TEST(BlockingModel, PairFeaturesCarryWhatTheFittedShapesSay) {
  Segments segs{boxSegment(1, "target", {0, 0}, 0.10, 0.04, 0, 0.03), boxSegment(2, "on top", {0.0, 0}, 0.03, 0.08, 0.03, 0.06)};
  const OcclusionGraph graph{2, {edge(1, 0)}};
  ShapeFits fits;
  fits.fits.resize(2);
  for (auto& f : fits.fits) f.fitted = true;
  fits.fits[0].residual = 0.002;
  fits.fits[1].residual = 0.004;
  fits.fits[1].in_front = 0.25;
  fits.fits[0].outside_mask = 0.125;
  fits.blockers = {{1}, {}};
  fits.clear_blockers = {{}, {}};
  auto at = [&](const BlockingParams& p, const std::string& name) { return featureOf(segs, graph, p, 1, 0, name); };
  BlockingParams with;
  with.shape_fits = &fits;
  EXPECT_EQ(at(with, "shapes_fitted"), 1.0);
  EXPECT_EQ(at(with, "fitted_blocker_above"), 1.0);
  EXPECT_EQ(at(with, "fitted_blocker_clear_above"), 0.0);
  EXPECT_EQ(at(with, "fitted_blocked_above"), 0.0);
  EXPECT_DOUBLE_EQ(at(with, "fit_residual_mm"), 4.0);
  EXPECT_DOUBLE_EQ(at(with, "fit_in_front"), 0.25);
  EXPECT_DOUBLE_EQ(at(with, "fit_outside_mask"), 0.125);
  EXPECT_DOUBLE_EQ(at(with, "blocked_fit_residual_mm"), 2.0);
  EXPECT_DOUBLE_EQ(at(with, "blocker_fit_residual_mm"), 4.0);
  // Without heights the seen points are not set against the shapes, nor the shapes against
  // each other.
  EXPECT_EQ(at(with, "blocked_shape_fitted"), 0.0);
  EXPECT_EQ(at(with, "log_fitted_blocker_cells_above"), 0.0);
  EXPECT_EQ(at(with, "fitted_blocker_near_mm"), 40.0);
  // The target's shape is its 3 cm slab; every seen point of the box on it lies above it,
  // and none of the target's lies above the box's shape.
  fits.fits[0].mesh = transformed(shapes::box(0.10, 0.04, 0.03), Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.015)));
  fits.fits[1].mesh = transformed(shapes::box(0.03, 0.08, 0.03), Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.045)));
  fits.heights = {shapeHeights(fits.fits[0].mesh), shapeHeights(fits.fits[1].mesh)};
  const double over = static_cast<double>(pointsAgainst(fits.heights[0], segs[1].points, 0.004).above);
  EXPECT_GT(over, 0.3 * segs[1].points.size());
  EXPECT_EQ(at(with, "blocked_shape_fitted"), 1.0);
  EXPECT_DOUBLE_EQ(at(with, "log_blocker_seen_above_fitted_blocked"), std::log1p(over));
  EXPECT_DOUBLE_EQ(at(with, "blocker_seen_above_fitted_blocked"), over / segs[1].points.size());
  EXPECT_EQ(at(with, "blocker_seen_below_fitted_blocked"), 0.0);
  EXPECT_EQ(at(with, "blocked_seen_above_fitted_blocker"), 0.0);
  // The box's shape rises above the slab's over their common cells (the half of the box
  // across the slab's 4 cm); the slab nowhere above the box.
  const ShapeOverShape cells = shapeOverShape(fits.heights[1], fits.heights[0], 0.002, 0.01, 0.04);
  EXPECT_GT(cells.above, 0.4 * cells.upper_cells);
  EXPECT_LT(cells.above, 0.8 * cells.upper_cells);
  EXPECT_DOUBLE_EQ(at(with, "log_fitted_blocker_cells_above"), std::log1p(cells.above));
  EXPECT_DOUBLE_EQ(at(with, "fitted_blocker_cells_above_share"), double(cells.above) / cells.upper_cells);
  EXPECT_EQ(at(with, "fitted_blocker_near_mm"), 0.0);
  EXPECT_EQ(at(with, "log_fitted_blocked_cells_above"), 0.0);
  EXPECT_EQ(at(with, "fitted_blocked_near_mm"), 40.0);
  // The other way round the box's seen top is the blocker's: it lies above the target.
  EXPECT_GT(featureOf(segs, graph, with, 0, 1, "blocked_seen_above_fitted_blocker"), 0.3);
  EXPECT_GT(featureOf(segs, graph, with, 0, 1, "log_fitted_blocked_cells_above"), 0.0);
  // One of the two not fitted: nothing is said of the shapes.
  fits.fits[1].fitted = false;
  EXPECT_EQ(at(with, "shapes_fitted"), 0.0);
  EXPECT_EQ(at(with, "fitted_blocker_above"), 0.0);
  EXPECT_EQ(at(with, "log_fitted_blocker_cells_above"), 0.0);
  EXPECT_EQ(at(with, "blocker_fit_residual_mm"), 0.0);
  EXPECT_EQ(at(with, "blocked_shape_fitted"), 1.0);
  EXPECT_EQ(at(BlockingParams{}, "shapes_fitted"), 0.0);
}

TEST(BlockingModel, TheRelationKeepsExactlyThePairsTheJudgeAccepts) {
  Segments segs{boxSegment(1, "target", {0, 0}, 0.10, 0.04, 0, 0.03), boxSegment(2, "on top", {0.02, 0}, 0.05, 0.03, 0.03, 0.06),
                boxSegment(3, "beside", {0, 0.045}, 0.05, 0.04, 0, 0.12)};
  const OcclusionGraph graph{3, {edge(1, 0), edge(2, 0)}};
  // The thresholds drop the neighbour beside.
  EXPECT_EQ(BlockingRelation(0, segs, graph).blockers(), std::vector<int>{1});
  // A judge that accepts every pair keeps it, and says so in the evidence.
  const BlockingModel yes = constantJudge(3), no = constantJudge(-3);
  BlockingParams params;
  params.model = &yes;
  const BlockingRelation all(0, segs, graph, params);
  EXPECT_EQ(all.blockers(), (std::vector<int>{1, 2}));
  for (const auto& e : all.edges()) {
    EXPECT_NE(e.evidence.find("learned: blocks with probability 0.95"), std::string::npos) << e.evidence;
    EXPECT_NEAR(e.strength, 1 / (1 + std::exp(-3.0)), 1e-12);
  }
  // One that accepts none leaves the target free; a probability cut above it too.
  params.model = &no;
  EXPECT_TRUE(BlockingRelation(0, segs, graph, params).blockers().empty());
  params.model = &yes;
  params.min_probability = 0.99;
  EXPECT_TRUE(BlockingRelation(0, segs, graph, params).blockers().empty());
}

TEST(LikelyPicks, TheTopOfAChainIsMostProbablyRight) {
  const Segments segs = chainOfThree();
  const OcclusionGraph graph{3, {edge(2, 1), edge(1, 0)}};
  const BlockingModel judge = occlusionJudge();
  BlockingParams params;
  params.model = &judge;
  const auto picks = likelyPicks({0}, segs, graph, params);
  ASSERT_EQ(picks.size(), 3u);
  EXPECT_EQ(picks[0].segment, 2);
  // Free: nothing has an edge into the tuna; useful: two edges of 0.95 lead to the sponge.
  EXPECT_GT(picks[0].free, 0.8);
  EXPECT_NEAR(picks[0].useful, 0.95 * 0.95, 1e-9);
  EXPECT_NEAR(picks[0].score, picks[0].free * picks[0].useful, 1e-12);
  // Ranked with the chain's probability under a root; with the exponent at 1, by the score.
  EXPECT_NEAR(picks[0].rank, picks[0].free * std::pow(picks[0].useful, params.useful_exponent), 1e-12);
  EXPECT_GT(picks[0].rank, picks[0].score);
  params.useful_exponent = 1;
  for (const auto& p : likelyPicks({0}, segs, graph, params)) EXPECT_DOUBLE_EQ(p.rank, p.score);
  params.useful_exponent = 0.5;
  for (const auto& p : picks) {
    if (p.segment == 0) {
      EXPECT_EQ(p.useful, 1.0);
    }
    if (p.segment != 2) {
      EXPECT_LT(p.score, picks[0].score);
    }
  }
  // Without the edge into the sponge, the sponge itself is the pick.
  EXPECT_EQ(likelyPicks({0}, segs, OcclusionGraph{3, {edge(2, 1)}}, params).front().segment, 0);
  EXPECT_THROW(likelyPicks({0}, segs, graph, BlockingParams{}), std::invalid_argument);
  EXPECT_THROW(likelyPicks({3}, segs, graph, params), std::invalid_argument);
  EXPECT_THROW(likelyPicks({}, segs, graph, params), std::invalid_argument);
  // Every pick says which target its chain ends at.
  for (const auto& p : picks) EXPECT_EQ(p.toward, 0);
}

// A pick ranker over the picks' features orders them by its own probability, which is then
// each pick's score: here one that trusts targets above all.
TEST(LikelyPicks, APickRankerOrdersThePicksByItsProbability) {
  const Segments segs = chainOfThree();
  const OcclusionGraph graph{3, {edge(2, 1), edge(1, 0)}};
  BlockingModel judge = occlusionJudge();
  BlockingParams params;
  params.model = &judge;
  const auto plain = likelyPicks({0}, segs, graph, params);
  ASSERT_EQ(plain.front().segment, 2);
  const auto& names = pickFeatureNames();
  auto at = [&](const char* name) { return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin()); };
  for (const auto& p : plain) {
    ASSERT_EQ(p.features.size(), names.size());
    EXPECT_EQ(p.features[at("is_target")], p.segment == 0 ? 1.0 : 0.0);
    EXPECT_EQ(p.features[at("chain_steps")], p.segment == 0 ? 0.0 : p.segment == 1 ? 1.0 : 2.0);
    EXPECT_NEAR(p.features[at("log_free")], std::log(p.free), 1e-9);
    EXPECT_EQ(p.features[at("targets")], 1.0);
  }
  const auto n = static_cast<Eigen::Index>(names.size());
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  w[static_cast<Eigen::Index>(at("is_target"))] = 4;
  judge.setPickRanker(BlockingModel(names, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Ones(n), Eigen::MatrixXd(0, n),
                                    Eigen::VectorXd(), w, -2));
  const auto ranked = likelyPicks({0}, segs, graph, params);
  ASSERT_EQ(ranked.size(), 3u);
  EXPECT_EQ(ranked.front().segment, 0);
  EXPECT_NEAR(ranked.front().score, 1 / (1 + std::exp(-2.0)), 1e-12);
  for (const auto& p : ranked) EXPECT_EQ(p.rank, p.score);
  // Free and useful are still the judge's.
  for (const auto& p : ranked)
    for (const auto& q : plain)
      if (p.segment == q.segment) {
        EXPECT_EQ(p.free, q.free);
        EXPECT_EQ(p.useful, q.useful);
      }
  judge.setPickRanker(std::nullopt);
  EXPECT_EQ(likelyPicks({0}, segs, graph, params).front().segment, 2);
}

TEST(LikelyPicks, AnotherSegmentOfTheClassThatIsFreeIsAsGoodAsTheTarget) {
  // Tuna can on mint box on sponge, and a second sponge (3) lying free beside them.
  Segments segs = chainOfThree();
  segs.push_back(boxSegment(12, "sponge", {0.2, 0.2}, 0.08, 0.05, 0, 0.03));
  const OcclusionGraph graph{4, {edge(2, 1), edge(1, 0)}};
  const BlockingModel judge = occlusionJudge();
  BlockingParams params;
  params.model = &judge;
  const auto picks = likelyPicks({0, 3}, segs, graph, params);
  ASSERT_EQ(picks.size(), 4u);
  EXPECT_EQ(picks[0].segment, 3);
  EXPECT_EQ(picks[0].toward, 3);
  EXPECT_EQ(picks[0].useful, 1.0);
  for (const auto& p : picks) {
    if (p.segment == 1 || p.segment == 2) {
      EXPECT_EQ(p.toward, 0);
    }
  }
}

namespace {

// The decision for a sponge with the occlusion judge, the segments' boxes as occupancy.
Decision decideSponge(const Segments& segs, const OcclusionGraph& graph) {
  const BlockingModel judge = occlusionJudge();
  DecisionParams params;
  params.blocking.model = &judge;
  BoxOccupancy occ;
  occ.addSegments(segs);
  return DecisionMaker({}, {}, params).decide({12, "sponge", Eigen::Vector3d(0.11, 0.07, 0.04)}, segs, graph, &occ);
}

}  // namespace

TEST(LikelyPicks, TheDecisionMakerGraspsTheMostLikelyAndOrdersFromIt) {
  const Decision d = decideSponge(chainOfThree(), OcclusionGraph{3, {edge(2, 1), edge(1, 0)}});
  ASSERT_EQ(d.action.kind, ActionKind::Grasp) << d.action.reason;
  EXPECT_EQ(d.action.grasp.segment, 2);
  EXPECT_EQ(d.next_object, 2);
  EXPECT_EQ(d.order, (std::vector<int>{2, 1, 0}));
  EXPECT_NE(d.action.reason.find("the most likely pick"), std::string::npos) << d.action.reason;
}

TEST(LikelyPicks, TheDecisionMakerTakesAFreeSegmentOfTheClassOverTheChosenOne) {
  // The chooser prefers the first sponge (scored higher), under the mint box and the tuna
  // can; a second sponge lies free beside them.
  Segments segs = chainOfThree();
  segs.push_back(boxSegment(12, "sponge", {0.0, 0.1}, 0.08, 0.05, 0, 0.03));
  segs[0].score = 0.9;
  segs[3].score = 0.5;
  const OcclusionGraph graph{4, {edge(2, 1), edge(1, 0)}};
  const Decision d = decideSponge(segs, graph);
  ASSERT_EQ(d.instances.size(), 2u);
  EXPECT_EQ(d.instances.front().segment, 0);
  ASSERT_EQ(d.action.kind, ActionKind::Grasp) << d.action.reason;
  EXPECT_EQ(d.action.grasp.segment, 3);
  EXPECT_EQ(d.target, 3);
  EXPECT_EQ(d.order, std::vector<int>{3});
  EXPECT_TRUE(d.blockers.empty());
  EXPECT_NE(std::find_if(d.evidence.begin(), d.evidence.end(),
                         [](const std::string& e) { return e.find("the one the most likely pick leads to") != std::string::npos; }),
            d.evidence.end());
  // Seen as a sliver (5 % of it), the second sponge is more likely a false detection: the
  // chain to the chosen one is taken.
  segs[3].hidden_fraction = 0.95;
  const Decision sliver = decideSponge(segs, graph);
  ASSERT_EQ(sliver.action.kind, ActionKind::Grasp) << sliver.action.reason;
  EXPECT_EQ(sliver.action.grasp.segment, 2);
  EXPECT_EQ(sliver.target, 0);
  EXPECT_EQ(sliver.order, (std::vector<int>{2, 1, 0}));
}

TEST(LikelyPicks, AnUnlikelyPickIsNotGraspedWhenTheLikelyOneHasNoHold) {
  // A cereal box too wide for the jaws lies on the sponge; the sponge's own grasp would be
  // a pick that is wrong with probability 0.95.
  Segments segs{boxSegment(12, "sponge", {0.0, 0.0}, 0.10, 0.04, 0, 0.03), boxSegment(9, "cereal_box", {0.04, 0.0}, 0.13, 0.10, 0.03, 0.08)};
  hideUnder(segs[0], segs[1]);
  const OcclusionGraph graph{2, {edge(1, 0)}};
  const BlockingModel judge = occlusionJudge();
  DecisionParams params;
  params.blocking.model = &judge;
  const TargetSpec sponge{12, "sponge", Eigen::Vector3d(0.11, 0.07, 0.04)};
  const Decision pushed = DecisionMaker({}, {}, params).decide(sponge, segs, graph, nullptr);
  ASSERT_EQ(pushed.action.kind, ActionKind::Sweep) << pushed.action.reason;  // the cereal box is pushed
  EXPECT_NE(pushed.action.reason.find("push segment 1"), std::string::npos) << pushed.action.reason;
  params.push_when_stuck = false;
  const Decision d = DecisionMaker({}, {}, params).decide(sponge, segs, graph, nullptr);
  EXPECT_EQ(d.action.kind, ActionKind::None) << d.action.reason;
  EXPECT_EQ(d.next_object, 1);
  EXPECT_NE(d.action.reason.find("too wide for the gripper"), std::string::npos) << d.action.reason;
  // With the floor down to nothing, the sponge is grasped after all.
  params.min_fallback_probability = 0;
  const Decision any = DecisionMaker({}, {}, params).decide(sponge, segs, graph, nullptr);
  ASSERT_EQ(any.action.kind, ActionKind::Grasp) << any.action.reason;
  EXPECT_EQ(any.action.grasp.segment, 0);
}
