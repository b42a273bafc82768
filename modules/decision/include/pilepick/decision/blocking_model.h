#pragma once
/// \file
/// \brief A learned judge of blocking pairs: the probability that one segment must go before
/// another, from the evidence BlockingPair carries. Small perceptrons (one tanh layer, or
/// none: logistic regression) averaged, or boosted trees, trained on simulated piles whose
/// true shapes say which objects really block which.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pilepick/decision/boosted_trees.h"

namespace pilepick {

/// \brief One perceptron of a judge: `hidden` rows of `w1` (none: logistic regression on
/// the inputs, `w2` then one weight per input).
struct BlockingPerceptron {
  Eigen::MatrixXd w1;  ///< hidden x inputs
  Eigen::VectorXd b1;
  Eigen::VectorXd w2;  ///< hidden, or inputs when there is no hidden layer
  double b2 = 0;

  int hidden() const { return static_cast<int>(w1.rows()); }
};

/// \brief Whether `e` can rank picks as P(free) x P(useful) ^ e: 0 < e <= 4.
inline bool isUsefulExponent(double e) { return e > 0 && e <= 4; }

class BlockingModel {
public:
  BlockingModel() = default;
  /// \brief A model over `features` (their names, in order), inputs standardised by `mean` and
  /// `scale`, whose probability is the mean of its members' (several perceptrons from
  /// other initial weights err in other places, so their mean errs less). Throws
  /// std::invalid_argument when there is no member or a weight's shape does not fit.
  BlockingModel(std::vector<std::string> features, Eigen::VectorXd mean, Eigen::VectorXd scale,
                std::vector<BlockingPerceptron> members);
  /// \brief A model of boosted trees over the standardised inputs. Throws
  /// std::invalid_argument when a tree reads past the features (BoostedTrees::check).
  BlockingModel(std::vector<std::string> features, Eigen::VectorXd mean, Eigen::VectorXd scale, BoostedTrees trees);
  /// \brief A model of one perceptron.
  BlockingModel(std::vector<std::string> features, Eigen::VectorXd mean, Eigen::VectorXd scale, Eigen::MatrixXd w1,
                Eigen::VectorXd b1, Eigen::VectorXd w2, double b2);

  /// \brief P(blocks) for one feature vector: the model's features in order, or, after
  /// readFrom, vectors laid out as `given` there. Throws std::invalid_argument when its
  /// length is not that.
  double probability(const std::vector<double>& x) const;

  /// \brief From now on, feature vectors come laid out as `given` (names, in order) and the
  /// model picks its own features out of them by name, so a model made on fewer features
  /// keeps working when more are computed. Throws std::invalid_argument naming the first
  /// feature of the model that `given` lacks.
  void readFrom(const std::vector<std::string>& given);

  const std::vector<std::string>& features() const { return features_; }
  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::VectorXd& scale() const { return scale_; }
  /// \brief The perceptrons averaged; none when the model is boosted trees.
  const std::vector<BlockingPerceptron>& members() const { return members_; }
  /// \brief The trees, or null when the model is perceptrons.
  const BoostedTrees* trees() const { return trees_ ? &*trees_ : nullptr; }

  /// \brief The exponent of P(useful) that picks should be ranked by with this judge
  /// (BlockingParams::useful_exponent), when it was chosen for it: how far a chain's product
  /// understates it depends on how the judge's probabilities are spread.
  const std::optional<double>& usefulExponent() const { return useful_exponent_; }
  /// \brief Throws std::invalid_argument unless isUsefulExponent.
  void setUsefulExponent(std::optional<double> exponent);

  /// \brief The model that ranks the candidate picks of this judge, P(taking it is right) from
  /// pickFeatureNames(); null when the picks are ranked by P(free) x P(useful) ^ e. It is
  /// fitted on picks this judge weighed, so it travels in the judge's file.
  const BlockingModel* pickRanker() const { return pick_ranker_.get(); }
  void setPickRanker(std::optional<BlockingModel> ranker);

private:
  std::vector<std::string> features_;
  std::vector<int> columns_;  // [k]: where feature k is in the vectors given; empty: in order
  std::size_t given_ = 0;     // their length, when columns_ is set
  Eigen::VectorXd mean_, scale_;
  std::vector<BlockingPerceptron> members_;
  std::optional<BoostedTrees> trees_;
  std::optional<double> useful_exponent_;
  std::shared_ptr<const BlockingModel> pick_ranker_;
};

/// \brief How fitBlockingModel trains.
struct BlockingFit {
  int hidden = 16;        ///< tanh units; 0 fits a logistic regression
  int iterations = 3000;  ///< full-batch Adam steps
  double learning_rate = 0.01;
  double weight_decay = 1e-4;  ///< L2 on the weights, per sample
  unsigned seed = 1;           ///< initial weights of the first member; member k starts from seed + k
  int members = 1;             ///< perceptrons averaged
  int threads = 0;             ///< members trained at once (0: one per core); the result does not depend on it
  /// \brief Set: boosted trees instead of perceptrons (their threads: `threads`).
  std::optional<BoostingFit> boosting;
};

/// \brief Fits a model to rows of `x` (one per pair, columns named `features`) and labels
/// `y` (1: blocks). Deterministic for a seed, whatever the threads. Throws std::invalid_argument on empty or
/// mis-sized input, or when only one label occurs.
BlockingModel fitBlockingModel(const std::vector<std::string>& features, const Eigen::MatrixXd& x,
                               const Eigen::VectorXd& y, const BlockingFit& fit = {});

}  // namespace pilepick
