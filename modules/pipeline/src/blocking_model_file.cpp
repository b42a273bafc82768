#include "pilepick/pipeline/blocking_model_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"
#include "pilepick/decision/blocking.h"

namespace pilepick {
namespace {

constexpr const char* kFormat = "pilepick blocking model 1";

Eigen::VectorXd vectorOf(const nlohmann::json& j, const std::string& path, const std::string& field, Eigen::Index n) {
  if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != n)
    throw InputError(path, field, "expected a list of " + std::to_string(n) + " numbers");
  Eigen::VectorXd v(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    if (!j[k].is_number() || !std::isfinite(j[k].get<double>())) throw InputError(path, field, "holds a value that is not a finite number");
    v[k] = j[k].get<double>();
  }
  return v;
}

nlohmann::json listOf(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

}  // namespace

BlockingModel loadBlockingModel(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the blocking model");
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(path, "", "not JSON");
  if (!j.contains("format") || !j["format"].is_string() || j["format"].get<std::string>() != kFormat) throw InputError(path, "format", std::string("expected \"") + kFormat + "\"");
  if (!j.contains("features") || !j["features"].is_array()) throw InputError(path, "features", "missing");
  std::vector<std::string> features;
  for (const auto& f : j["features"]) {
    if (!f.is_string()) throw InputError(path, "features", "holds a value that is not a name");
    features.push_back(f.get<std::string>());
  }
  for (const auto& f : features)
    if (std::find(blockingFeatureNames().begin(), blockingFeatureNames().end(), f) == blockingFeatureNames().end())
      throw InputError(path, "features", "takes " + f + ", a pair feature this pilepick does not compute; train it again");
  const Eigen::Index n = static_cast<Eigen::Index>(features.size());
  const int hidden = j.contains("hidden") && j["hidden"].is_number_integer() ? static_cast<int>(std::clamp<long long>(j["hidden"].get<long long>(), -1, 1025)) : -1;
  if (hidden < 0 || hidden > 1024) throw InputError(path, "hidden", "must be in 0..1024");
  auto field = [&](const char* name) -> const nlohmann::json& {
    if (!j.contains(name)) throw InputError(path, name, "missing");
    return j[name];
  };
  const Eigen::VectorXd mean = vectorOf(field("mean"), path, "mean", n);
  const Eigen::VectorXd scale = vectorOf(field("scale"), path, "scale", n);
  if (!(scale.array() > 0).all()) throw InputError(path, "scale", "holds a value that is not positive");
  Eigen::MatrixXd w1(hidden, n);
  const nlohmann::json& rows = field("w1");
  if (!rows.is_array() || static_cast<int>(rows.size()) != hidden) throw InputError(path, "w1", "expected " + std::to_string(hidden) + " rows");
  for (int r = 0; r < hidden; ++r) w1.row(r) = vectorOf(rows[r], path, "w1", n).transpose();
  const Eigen::VectorXd b1 = vectorOf(field("b1"), path, "b1", hidden);
  const Eigen::VectorXd w2 = vectorOf(field("w2"), path, "w2", hidden ? hidden : n);
  const Eigen::VectorXd b2 = vectorOf(nlohmann::json::array({field("b2")}), path, "b2", 1);
  BlockingModel model(features, mean, scale, w1, b1, w2, b2[0]);
  model.readFrom(blockingFeatureNames());
  return model;
}

void saveBlockingModel(const BlockingModel& model, const std::string& path) {
  nlohmann::json w1 = nlohmann::json::array();
  for (int r = 0; r < model.hidden(); ++r) w1.push_back(listOf(model.w1().row(r).transpose()));
  const nlohmann::json j = {{"format", kFormat}, {"features", model.features()}, {"hidden", model.hidden()},
                            {"mean", listOf(model.mean())}, {"scale", listOf(model.scale())}, {"w1", w1},
                            {"b1", listOf(model.b1())}, {"w2", listOf(model.w2())}, {"b2", model.b2()}};
  writeFileAtomically(path, j.dump(1) + "\n");
}

}  // namespace pilepick
