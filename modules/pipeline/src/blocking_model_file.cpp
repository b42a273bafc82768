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
#include "pilepick/decision/likely_picks.h"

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
BoostedTrees treesOf(const nlohmann::json& j, const std::string& path, const std::string& at, Eigen::Index n) {
  BoostedTrees trees;
  trees.base = numberOf(fieldOf(j, path, at, "base"), path, at + "base");
  const nlohmann::json& list = fieldOf(j, path, at, "trees");
  if (!list.is_array() || list.size() > 100000) throw InputError(path, at + "trees", "expected a list of at most 100000 trees");
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string where = at + "trees[" + std::to_string(k) + "]";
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
    throw InputError(path, at + "trees", e.what());
  }
  return trees;
}

// A model's inputs are found by name; its "feature_schema" says what the names meant when it
// was trained, which must be what they mean to this pilepick (`schema`).
void checkSchema(const nlohmann::json& j, const std::string& path, const std::string& where, int schema, const char* kind) {
  const std::string field = where + "feature_schema";
  if (!j.contains("feature_schema"))
    throw InputError(path, field, std::string("missing, so what its ") + kind + " features meant is unknown; train it again");
  const nlohmann::json& v = j["feature_schema"];
  if (!v.is_number_integer()) throw InputError(path, field, "must be an integer");
  if (v.get<long long>() != schema)
    throw InputError(path, field, std::to_string(v.get<long long>()) + ", but this pilepick computes the " + kind +
                                      " features of schema " + std::to_string(schema) + "; train it again");
}

// The model held by object `j` (the whole file, or its "pick_ranker"), over features that
// must be among `names`, of feature schema `schema`; `where` prefixes its fields in errors.
BlockingModel modelOf(const nlohmann::json& j, const std::string& path, const std::string& where,
                      const std::vector<std::string>& names, int schema, const char* kind) {
  if (!j.is_object()) throw InputError(path, where, "expected an object");
  const std::string format = j.contains("format") && j["format"].is_string() ? j["format"].get<std::string>() : "";
  if (format != kFormat && format != kFormatMembers && format != kFormatTrees)
    throw InputError(path, where + "format", std::string("expected \"") + kFormat + "\", \"" + kFormatMembers + "\" or \"" +
                                                 kFormatTrees + "\"");
  checkSchema(j, path, where, schema, kind);
  if (!j.contains("features") || !j["features"].is_array()) throw InputError(path, where + "features", "missing");
  std::vector<std::string> features;
  for (const auto& f : j["features"]) {
    if (!f.is_string()) throw InputError(path, where + "features", "holds a value that is not a name");
    features.push_back(f.get<std::string>());
  }
  for (const auto& f : features)
    if (std::find(names.begin(), names.end(), f) == names.end())
      throw InputError(path, where + "features", "takes " + f + ", a " + kind + " feature this pilepick does not compute; train it again");
  const Eigen::Index n = static_cast<Eigen::Index>(features.size());
  const Eigen::VectorXd mean = vectorOf(fieldOf(j, path, where, "mean"), path, where + "mean", n);
  const Eigen::VectorXd scale = vectorOf(fieldOf(j, path, where, "scale"), path, where + "scale", n);
  if (!(scale.array() > 0).all()) throw InputError(path, where + "scale", "holds a value that is not positive");
  std::optional<double> exponent;
  if (j.contains("useful_exponent")) {
    exponent = numberOf(j["useful_exponent"], path, where + "useful_exponent");
    if (!isUsefulExponent(*exponent)) throw InputError(path, where + "useful_exponent", "must be in (0, 4]");
  }
  // One perceptron's weights, from the top of the object or from one entry of "members".
  auto perceptron = [&](const nlohmann::json& o, const std::string& at) {
    const int hidden = o.is_object() && o.contains("hidden") && o["hidden"].is_number_integer()
                           ? static_cast<int>(std::clamp<long long>(o["hidden"].get<long long>(), -1, 1025))
                           : -1;
    if (hidden < 0 || hidden > 1024) throw InputError(path, at + "hidden", "must be in 0..1024");
    BlockingPerceptron m;
    m.w1.resize(hidden, n);
    const nlohmann::json& rows = fieldOf(o, path, at, "w1");
    if (!rows.is_array() || static_cast<int>(rows.size()) != hidden)
      throw InputError(path, at + "w1", "expected " + std::to_string(hidden) + " rows");
    for (int r = 0; r < hidden; ++r) m.w1.row(r) = vectorOf(rows[r], path, at + "w1", n).transpose();
    m.b1 = vectorOf(fieldOf(o, path, at, "b1"), path, at + "b1", hidden);
    m.w2 = vectorOf(fieldOf(o, path, at, "w2"), path, at + "w2", hidden ? hidden : n);
    m.b2 = numberOf(fieldOf(o, path, at, "b2"), path, at + "b2");
    return m;
  };
  // The perceptrons of format 1 (one, at the top) or 2 ("members").
  auto members = [&] {
    if (format == kFormat) return std::vector<BlockingPerceptron>{perceptron(j, where)};
    std::vector<BlockingPerceptron> out;
    const nlohmann::json& list = fieldOf(j, path, where, "members");
    if (!list.is_array() || list.empty() || list.size() > 64)
      throw InputError(path, where + "members", "expected a list of 1 to 64 perceptrons");
    for (std::size_t k = 0; k < list.size(); ++k)
      out.push_back(perceptron(list[k], where + "members[" + std::to_string(k) + "]."));
    return out;
  };
  BlockingModel model = format == kFormatTrees ? BlockingModel(features, mean, scale, treesOf(j, path, where, n))
                                               : BlockingModel(features, mean, scale, members());
  model.setUsefulExponent(exponent);
  model.readFrom(names);
  return model;
}

nlohmann::json weightsOf(const BlockingPerceptron& m) {
  nlohmann::json w1 = nlohmann::json::array();
  for (int r = 0; r < m.hidden(); ++r) w1.push_back(listOf(m.w1.row(r).transpose()));
  return nlohmann::json{{"hidden", m.hidden()}, {"w1", w1}, {"b1", listOf(m.b1)}, {"w2", listOf(m.w2)}, {"b2", m.b2}};
}

// A node: [value] (a leaf) or [feature, threshold, left, right] (a split).
nlohmann::json nodesOf(const RegressionTree& t) {
  nlohmann::json nodes = nlohmann::json::array();
  for (const TreeNode& node : t)
    nodes.push_back(node.feature < 0 ? nlohmann::json::array({node.value})
                                     : nlohmann::json::array({node.feature, node.threshold, node.left, node.right}));
  return nodes;
}

// A model's file but for a tree model's trees, which saveBlockingModel lays out one per line.
nlohmann::json headOf(const BlockingModel& model, int schema) {
  nlohmann::json j = {{"feature_schema", schema},
                      {"features", model.features()},
                      {"mean", listOf(model.mean())},
                      {"scale", listOf(model.scale())}};
  if (model.usefulExponent()) j["useful_exponent"] = *model.usefulExponent();
  if (const BoostedTrees* trees = model.trees()) {
    j["format"] = kFormatTrees;
    j["base"] = trees->base;
  } else if (model.members().size() == 1) {
    j["format"] = kFormat;
    j.update(weightsOf(model.members().front()));
  } else {
    j["format"] = kFormatMembers;
    nlohmann::json list = nlohmann::json::array();
    for (const auto& m : model.members()) list.push_back(weightsOf(m));
    j["members"] = list;
  }
  return j;
}

}  // namespace

BlockingModel loadBlockingModel(const std::string& path) {
  const nlohmann::json j = nlohmann::json::parse(readWholeFile(path), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(path, "", "not JSON");
  BlockingModel model = modelOf(j, path, "", blockingFeatureNames(), kBlockingFeatureSchema, "pair");
  if (j.contains("pick_ranker"))
    model.setPickRanker(modelOf(j["pick_ranker"], path, "pick_ranker.", pickFeatureNames(), kPickFeatureSchema, "pick"));
  return model;
}

void saveBlockingModel(const BlockingModel& model, const std::string& path) {
  // Trees go one per line: indenting every number would make the file several times larger.
  // Their lists stand in the JSON as placeholders, replaced in its text.
  auto treeList = [](const BoostedTrees& trees) {
    std::string list;
    for (const RegressionTree& t : trees.trees) list += (list.empty() ? "\n  " : ",\n  ") + nodesOf(t).dump();
    return "[" + list + "\n ]";
  };
  const std::string own = "@trees@", ranker_own = "@pick_ranker.trees@";
  nlohmann::json j = headOf(model, kBlockingFeatureSchema);
  if (model.trees()) j["trees"] = own;
  const BlockingModel* ranker = model.pickRanker();
  if (ranker) {
    j["pick_ranker"] = headOf(*ranker, kPickFeatureSchema);
    if (ranker->trees()) j["pick_ranker"]["trees"] = ranker_own;
  }
  std::string text = j.dump(1);
  auto fill = [&](const std::string& placeholder, const BoostedTrees& trees) {
    const std::string quoted = "\"" + placeholder + "\"";
    text.replace(text.find(quoted), quoted.size(), treeList(trees));
  };
  if (model.trees()) fill(own, *model.trees());
  if (ranker && ranker->trees()) fill(ranker_own, *ranker->trees());
  writeFileAtomically(path, text + "\n");
}

}  // namespace pilepick
