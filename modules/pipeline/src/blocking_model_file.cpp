#include "pilepick/pipeline/blocking_model_file.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"
#include "pilepick/core/read_file.h"
#include "pilepick/decision/blocking.h"

namespace pilepick {
namespace {

constexpr const char* kFormat = "pilepick blocking model 1";          // one perceptron, its weights at the top
constexpr const char* kFormatMembers = "pilepick blocking model 2";   // "members": a list of perceptrons
constexpr const char* kFormatTrees = "pilepick blocking model 3";     // "base" and "trees": boosted trees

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

// Member `name` of object `o`, which sits at `where` in the file.
const nlohmann::json& fieldOf(const nlohmann::json& o, const std::string& path, const std::string& where, const char* name) {
  if (!o.is_object() || !o.contains(name)) throw InputError(path, where + name, "missing");
  return o[name];
}

double numberOf(const nlohmann::json& j, const std::string& path, const std::string& field) {
  return vectorOf(nlohmann::json::array({j}), path, field, 1)[0];
}

nlohmann::json listOf(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

// The trees of a "pilepick blocking model 3" file over `n` features.
BoostedTrees treesOf(const nlohmann::json& j, const std::string& path, Eigen::Index n) {
  BoostedTrees trees;
  trees.base = numberOf(fieldOf(j, path, "", "base"), path, "base");
  const nlohmann::json& list = fieldOf(j, path, "", "trees");
  if (!list.is_array() || list.size() > 100000) throw InputError(path, "trees", "expected a list of at most 100000 trees");
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string where = "trees[" + std::to_string(k) + "]";
    if (!list[k].is_array() || list[k].empty() || list[k].size() > 65536)
      throw InputError(path, where, "expected a list of 1 to 65536 nodes");
    RegressionTree tree;
    // A node: [value] (a leaf) or [feature, threshold, left, right] (a split).
    for (const auto& node : list[k]) {
      const Eigen::VectorXd v = vectorOf(node, path, where, node.is_array() && node.size() == 1 ? 1 : 4);
      if (v.size() == 1) {
        tree.push_back({-1, 0, -1, -1, v[0]});
        continue;
      }
      if (v[0] != std::floor(v[0]) || v[2] != std::floor(v[2]) || v[3] != std::floor(v[3]) || v[0] < 0 || v[0] >= n ||
          v[2] < 0 || v[3] < 0 || v[2] > 65536 || v[3] > 65536)
        throw InputError(path, where, "a split's feature or child is not an index");
      tree.push_back({static_cast<int>(v[0]), v[1], static_cast<int>(v[2]), static_cast<int>(v[3]), 0});
    }
    trees.trees.push_back(std::move(tree));
  }
  try {
    trees.check(static_cast<int>(n));
  } catch (const std::invalid_argument& e) {
    throw InputError(path, "trees", e.what());
  }
  return trees;
}

}  // namespace

BlockingModel loadBlockingModel(const std::string& path) {
  const nlohmann::json j = nlohmann::json::parse(readWholeFile(path), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(path, "", "not JSON");
  const std::string format = j.contains("format") && j["format"].is_string() ? j["format"].get<std::string>() : "";
  if (format != kFormat && format != kFormatMembers && format != kFormatTrees)
    throw InputError(path, "format", std::string("expected \"") + kFormat + "\", \"" + kFormatMembers + "\" or \"" +
                                         kFormatTrees + "\"");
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
  const Eigen::VectorXd mean = vectorOf(fieldOf(j, path, "", "mean"), path, "mean", n);
  const Eigen::VectorXd scale = vectorOf(fieldOf(j, path, "", "scale"), path, "scale", n);
  if (!(scale.array() > 0).all()) throw InputError(path, "scale", "holds a value that is not positive");
  std::optional<double> exponent;
  if (j.contains("useful_exponent")) {
    exponent = numberOf(j["useful_exponent"], path, "useful_exponent");
    if (!isUsefulExponent(*exponent)) throw InputError(path, "useful_exponent", "must be in (0, 4]");
  }
  // One perceptron's weights, from the top of the file or from one entry of "members".
  auto perceptron = [&](const nlohmann::json& o, const std::string& where) {
    const int hidden = o.is_object() && o.contains("hidden") && o["hidden"].is_number_integer()
                           ? static_cast<int>(std::clamp<long long>(o["hidden"].get<long long>(), -1, 1025))
                           : -1;
    if (hidden < 0 || hidden > 1024) throw InputError(path, where + "hidden", "must be in 0..1024");
    BlockingPerceptron m;
    m.w1.resize(hidden, n);
    const nlohmann::json& rows = fieldOf(o, path, where, "w1");
    if (!rows.is_array() || static_cast<int>(rows.size()) != hidden)
      throw InputError(path, where + "w1", "expected " + std::to_string(hidden) + " rows");
    for (int r = 0; r < hidden; ++r) m.w1.row(r) = vectorOf(rows[r], path, where + "w1", n).transpose();
    m.b1 = vectorOf(fieldOf(o, path, where, "b1"), path, where + "b1", hidden);
    m.w2 = vectorOf(fieldOf(o, path, where, "w2"), path, where + "w2", hidden ? hidden : n);
    m.b2 = numberOf(fieldOf(o, path, where, "b2"), path, where + "b2");
    return m;
  };
  // The perceptrons of format 1 (one, at the top) or 2 ("members").
  auto members = [&] {
    if (format == kFormat) return std::vector<BlockingPerceptron>{perceptron(j, "")};
    std::vector<BlockingPerceptron> out;
    const nlohmann::json& list = fieldOf(j, path, "", "members");
    if (!list.is_array() || list.empty() || list.size() > 64) throw InputError(path, "members", "expected a list of 1 to 64 perceptrons");
    for (std::size_t k = 0; k < list.size(); ++k) out.push_back(perceptron(list[k], "members[" + std::to_string(k) + "]."));
    return out;
  };
  BlockingModel model = format == kFormatTrees ? BlockingModel(features, mean, scale, treesOf(j, path, n))
                                               : BlockingModel(features, mean, scale, members());
  model.setUsefulExponent(exponent);
  model.readFrom(blockingFeatureNames());
  return model;
}

void saveBlockingModel(const BlockingModel& model, const std::string& path) {
  auto weights = [](const BlockingPerceptron& m) {
    nlohmann::json w1 = nlohmann::json::array();
    for (int r = 0; r < m.hidden(); ++r) w1.push_back(listOf(m.w1.row(r).transpose()));
    return nlohmann::json{{"hidden", m.hidden()}, {"w1", w1}, {"b1", listOf(m.b1)}, {"w2", listOf(m.w2)}, {"b2", m.b2}};
  };
  nlohmann::json j = {{"features", model.features()}, {"mean", listOf(model.mean())}, {"scale", listOf(model.scale())}};
  if (model.usefulExponent()) j["useful_exponent"] = *model.usefulExponent();
  if (const BoostedTrees* trees = model.trees()) {
    j["format"] = kFormatTrees;
    j["base"] = trees->base;
    // One tree per line: indenting every number would make the file several times larger.
    std::string list;
    for (const RegressionTree& t : trees->trees) {
      nlohmann::json nodes = nlohmann::json::array();
      for (const TreeNode& node : t)
        nodes.push_back(node.feature < 0 ? nlohmann::json::array({node.value})
                                         : nlohmann::json::array({node.feature, node.threshold, node.left, node.right}));
      list += (list.empty() ? "\n  " : ",\n  ") + nodes.dump();
    }
    std::string text = j.dump(1);
    text.insert(text.rfind("\n}"), ",\n \"trees\": [" + list + "\n ]");
    writeFileAtomically(path, text + "\n");
    return;
  }
  if (model.members().size() == 1) {
    j["format"] = kFormat;
    j.update(weights(model.members().front()));
  } else {
    j["format"] = kFormatMembers;
    nlohmann::json list = nlohmann::json::array();
    for (const auto& m : model.members()) list.push_back(weights(m));
    j["members"] = list;
  }
  writeFileAtomically(path, j.dump(1) + "\n");
}

}  // namespace pilepick
