#include "pilepick/decision/blocking_model.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>

#include "pilepick/core/parallel.h"

namespace pilepick {
namespace {

double sigmoid(double z) { return z >= 0 ? 1.0 / (1.0 + std::exp(-z)) : std::exp(z) / (1.0 + std::exp(z)); }

// Adam on one parameter block.
struct Adam {
  Eigen::ArrayXd m, v;
  explicit Adam(Eigen::Index n) : m(Eigen::ArrayXd::Zero(n)), v(Eigen::ArrayXd::Zero(n)) {}
  void step(Eigen::Map<Eigen::ArrayXd> p, const Eigen::ArrayXd& g, double lr, int t) {
    constexpr double b1 = 0.9, b2 = 0.999, eps = 1e-8;
    m = b1 * m + (1 - b1) * g;
    v = b2 * v + (1 - b2) * g.square();
    const double c1 = 1 - std::pow(b1, t), c2 = 1 - std::pow(b2, t);
    p -= lr * (m / c1) / ((v / c2).sqrt() + eps);
  }
};

double logit(const BlockingPerceptron& m, const Eigen::VectorXd& z) {
  if (m.w1.rows() == 0) return m.w2.dot(z) + m.b2;
  return m.w2.dot((m.w1 * z + m.b1).array().tanh().matrix()) + m.b2;
}

// One perceptron from initial weights of `seed`: full-batch Adam on the mean log loss of
// the standardised rows `z`.
BlockingPerceptron fitPerceptron(const Eigen::MatrixXd& z, const Eigen::VectorXd& y, const BlockingFit& fit, unsigned seed) {
  const Eigen::Index n = z.rows(), d = z.cols();
  const double positives = y.sum();
  const int h = std::max(0, fit.hidden);
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto draw = [&](Eigen::Index rows, Eigen::Index cols, double sd) {
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index c = 0; c < cols; ++c)  // a fixed order, so the seed fixes the weights
      for (Eigen::Index r = 0; r < rows; ++r) m(r, c) = sd * normal(rng);
    return m;
  };
  Eigen::MatrixXd w1 = h ? draw(h, d, 1.0 / std::sqrt(double(d))) : Eigen::MatrixXd(0, d);
  Eigen::VectorXd b1 = Eigen::VectorXd::Zero(h);
  Eigen::VectorXd w2 = h ? Eigen::VectorXd(draw(h, 1, 1.0 / std::sqrt(double(h)))) : Eigen::VectorXd::Zero(d);
  double b2 = std::log(positives / (n - positives));
  Adam a1(w1.size()), ab1(b1.size()), a2(w2.size()), ab2(1);

  // Per-row buffers, allocated once: each is as large as the training set.
  Eigen::MatrixXd act(n, h), back(n, h);  // n x h
  Eigen::VectorXd logits(n), err(n);
  for (int t = 1; t <= fit.iterations; ++t) {
    // Forward, then the mean log-loss gradient, backwards.
    if (h) {
      act.noalias() = z * w1.transpose();
      act.rowwise() += b1.transpose();
      act = act.array().tanh();
      logits.noalias() = act * w2;
    } else {
      logits.noalias() = z * w2;
    }
    logits.array() += b2;
    err = logits.unaryExpr([](double v) { return sigmoid(v); }) - y;  // dLoss/dlogit
    const double inv = 1.0 / double(n);
    Eigen::VectorXd g2 = h ? Eigen::VectorXd(act.transpose() * err) : Eigen::VectorXd(z.transpose() * err);
    g2 = g2 * inv + fit.weight_decay * w2;
    Eigen::ArrayXd gb2(1);
    gb2[0] = err.sum() * inv;
    if (h) {
      back.noalias() = err * w2.transpose();
      back.array() *= 1.0 - act.array().square();
      Eigen::MatrixXd g1 = back.transpose() * z * inv + fit.weight_decay * w1;
      const Eigen::VectorXd gb1 = back.colwise().sum().transpose() * inv;
      a1.step(Eigen::Map<Eigen::ArrayXd>(w1.data(), w1.size()), Eigen::Map<const Eigen::ArrayXd>(g1.data(), g1.size()),
              fit.learning_rate, t);
      ab1.step(Eigen::Map<Eigen::ArrayXd>(b1.data(), b1.size()), gb1.array(), fit.learning_rate, t);
    }
    a2.step(Eigen::Map<Eigen::ArrayXd>(w2.data(), w2.size()), g2.array(), fit.learning_rate, t);
    ab2.step(Eigen::Map<Eigen::ArrayXd>(&b2, 1), gb2, fit.learning_rate, t);
  }
  return {w1, b1, w2, b2};
}

}  // namespace

BlockingModel::BlockingModel(std::vector<std::string> features, Eigen::VectorXd mean, Eigen::VectorXd scale,
                             std::vector<BlockingPerceptron> members)
    : features_(std::move(features)), mean_(std::move(mean)), scale_(std::move(scale)), members_(std::move(members)) {
  const Eigen::Index n = static_cast<Eigen::Index>(features_.size());
  if (members_.empty()) throw std::invalid_argument("blocking model: no perceptron");
  bool shapes = mean_.size() == n && scale_.size() == n;
  for (const auto& m : members_)
    shapes = shapes && (m.w1.rows() == 0 ? m.w2.size() == n
                                         : m.w1.cols() == n && m.b1.size() == m.w1.rows() && m.w2.size() == m.w1.rows());
  if (!shapes) throw std::invalid_argument("blocking model: weight shapes do not match its " + std::to_string(n) + " features");
  if (!(scale_.array() > 0).all()) throw std::invalid_argument("blocking model: a feature scale is not positive");
}

BlockingModel::BlockingModel(std::vector<std::string> features, Eigen::VectorXd mean, Eigen::VectorXd scale,
                             BoostedTrees trees)
    : features_(std::move(features)), mean_(std::move(mean)), scale_(std::move(scale)), trees_(std::move(trees)) {
  const Eigen::Index n = static_cast<Eigen::Index>(features_.size());
  if (mean_.size() != n || scale_.size() != n)
    throw std::invalid_argument("blocking model: mean and scale do not match its " + std::to_string(n) + " features");
  if (!(scale_.array() > 0).all()) throw std::invalid_argument("blocking model: a feature scale is not positive");
  trees_->check(static_cast<int>(n));
}

BlockingModel::BlockingModel(std::vector<std::string> features, Eigen::VectorXd mean, Eigen::VectorXd scale,
                             Eigen::MatrixXd w1, Eigen::VectorXd b1, Eigen::VectorXd w2, double b2)
    : BlockingModel(std::move(features), std::move(mean), std::move(scale),
                    std::vector<BlockingPerceptron>{{std::move(w1), std::move(b1), std::move(w2), b2}}) {}

double BlockingModel::probability(const std::vector<double>& x) const {
  const std::size_t expected = columns_.empty() ? features_.size() : given_;
  if (x.size() != expected)
    throw std::invalid_argument("blocking model: " + std::to_string(x.size()) + " features given, the model takes " +
                                std::to_string(expected));
  const Eigen::Index n = static_cast<Eigen::Index>(features_.size());
  Eigen::VectorXd z(n);
  for (Eigen::Index k = 0; k < n; ++k) z[k] = x[columns_.empty() ? static_cast<std::size_t>(k) : columns_[k]];
  const Eigen::VectorXd standardised = (z - mean_).cwiseQuotient(scale_);
  if (trees_) return sigmoid(trees_->logit(standardised));
  double sum = 0;
  for (const auto& m : members_) sum += sigmoid(logit(m, standardised));
  return sum / static_cast<double>(members_.size());
}

void BlockingModel::setUsefulExponent(std::optional<double> exponent) {
  if (exponent && !isUsefulExponent(*exponent))
    throw std::invalid_argument("blocking model: the useful exponent must be in (0, 4]");
  useful_exponent_ = exponent;
}

void BlockingModel::setPickRanker(std::optional<BlockingModel> ranker) {
  pick_ranker_ = ranker ? std::make_shared<const BlockingModel>(std::move(*ranker)) : nullptr;
}

void BlockingModel::readFrom(const std::vector<std::string>& given) {
  std::vector<int> columns;
  for (const auto& f : features_) {
    const auto at = std::find(given.begin(), given.end(), f);
    if (at == given.end()) throw std::invalid_argument("blocking model: takes the feature " + f + ", which is not given");
    columns.push_back(static_cast<int>(at - given.begin()));
  }
  columns_ = std::move(columns);
  given_ = given.size();
}

BlockingModel fitBlockingModel(const std::vector<std::string>& features, const Eigen::MatrixXd& x,
                               const Eigen::VectorXd& y, const BlockingFit& fit) {
  const Eigen::Index n = x.rows(), d = x.cols();
  if (n == 0 || d == 0) throw std::invalid_argument("blocking model: no training pairs");
  if (d != static_cast<Eigen::Index>(features.size()) || y.size() != n)
    throw std::invalid_argument("blocking model: " + std::to_string(d) + " columns, " + std::to_string(features.size()) +
                                " feature names and " + std::to_string(y.size()) + " labels for " + std::to_string(n) + " rows");
  const double positives = y.sum();
  if (positives <= 0 || positives >= n) throw std::invalid_argument("blocking model: the training pairs hold one label only");

  const Eigen::VectorXd mean = x.colwise().mean().transpose();
  Eigen::VectorXd scale = ((x.rowwise() - mean.transpose()).array().square().colwise().sum() / double(n)).sqrt().transpose();
  for (Eigen::Index k = 0; k < d; ++k)
    if (!(scale[k] > 1e-9)) scale[k] = 1;  // a constant column: left as it is
  const Eigen::MatrixXd z = (x.rowwise() - mean.transpose()).array().rowwise() / scale.transpose().array();

  if (fit.boosting) {
    BoostingFit boosting = *fit.boosting;
    boosting.threads = fit.threads;
    return BlockingModel(features, mean, scale, fitBoostedTrees(z, y, boosting));
  }
  if (fit.members < 1) throw std::invalid_argument("blocking model: at least one member");
  std::vector<BlockingPerceptron> members(static_cast<std::size_t>(fit.members));
  forEachIndex(members.size(), fit.threads, [&](std::size_t k) {
    members[k] = fitPerceptron(z, y, fit, fit.seed + static_cast<unsigned>(k));
  });
  return BlockingModel(features, mean, scale, std::move(members));
}

}  // namespace pilepick
