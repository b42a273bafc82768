#pragma once
/// \file
/// \brief A learned judge of blocking pairs: the probability that one segment must go before
/// another, from the evidence BlockingPair carries. A small perceptron (one tanh layer, or
/// none: logistic regression), trained on simulated piles whose true shapes say which objects
/// really block which.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace pilepick {

class BlockingModel {
public:
  BlockingModel() = default;
  /// \brief A model over `features` (their names, in order), inputs standardised by `mean` and
  /// `scale`; `hidden` rows of `w1` (zero: logistic regression on the inputs).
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
  const Eigen::MatrixXd& w1() const { return w1_; }
  const Eigen::VectorXd& b1() const { return b1_; }
  const Eigen::VectorXd& w2() const { return w2_; }
  double b2() const { return b2_; }
  int hidden() const { return static_cast<int>(w1_.rows()); }

private:
  double logit(const Eigen::VectorXd& standardised) const;

  std::vector<std::string> features_;
  std::vector<int> columns_;  // [k]: where feature k is in the vectors given; empty: in order
  std::size_t given_ = 0;     // their length, when columns_ is set
  Eigen::VectorXd mean_, scale_;
  Eigen::MatrixXd w1_;  // hidden x inputs
  Eigen::VectorXd b1_;
  Eigen::VectorXd w2_;  // hidden, or inputs when there is no hidden layer
  double b2_ = 0;
};

/// \brief How fitBlockingModel trains.
struct BlockingFit {
  int hidden = 16;        ///< tanh units; 0 fits a logistic regression
  int iterations = 3000;  ///< full-batch Adam steps
  double learning_rate = 0.01;
  double weight_decay = 1e-4;  ///< L2 on the weights, per sample
  unsigned seed = 1;           ///< initial weights
};

/// \brief Fits a model to rows of `x` (one per pair, columns named `features`) and labels
/// `y` (1: blocks). Deterministic for a seed. Throws std::invalid_argument on empty or
/// mis-sized input, or when only one label occurs.
BlockingModel fitBlockingModel(const std::vector<std::string>& features, const Eigen::MatrixXd& x,
                               const Eigen::VectorXd& y, const BlockingFit& fit = {});

}  // namespace pilepick
