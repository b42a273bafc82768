#include "pilepick/config/bench_config.h"

#include <algorithm>

#include "class_list.h"
#include "arrangements_field.h"
#include "depth_noise_field.h"
#include "pilepick/config/yaml_field.h"

namespace pilepick {
namespace {

// A non-empty list of distinct names, each one of `known`.
std::vector<std::string> nameList(const yaml::Field& root, const char* key, const std::vector<std::string>& known,
                                  const char* what, std::vector<std::string> fallback) {
  if (!root.has(key)) return fallback;
  const yaml::Field list = root[key];
  list.requireSequence();
  if (list.size() == 0) list.fail(std::string("no ") + what + "s");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string s = list[i].asOneOf(known, what);
    if (std::find(out.begin(), out.end(), s) != out.end()) list[i].fail(std::string(what) + " '" + s + "' listed twice");
    out.push_back(s);
  }
  return out;
}

}  // namespace

BenchConfig loadBenchConfig(const std::string& path, const std::vector<std::string>& known_classes,
                            const std::vector<std::string>& known_policies,
                            const std::vector<std::string>& known_segmenters) {
  const yaml::Field root = yaml::Field::load(path);
  root.requireMapWith({"name", "piles", "objects", "classes", "seed", "hidden_target_share", "step_limit", "policies", "segmenters", "noise", "arrangements"});
  BenchConfig c;
  c.name = root.require("name").asString();
  c.piles = static_cast<int>(yaml::boundedInt(root, "piles", c.piles, 1, kMaxBenchPiles));
  c.objects = static_cast<int>(yaml::boundedInt(root, "objects", c.objects, 1, 40));
  c.seed = static_cast<std::uint64_t>(yaml::boundedInt(root, "seed", 0, 0, 1L << 62));
  c.hidden_target_share = yaml::boundedDouble(root, "hidden_target_share", c.hidden_target_share, 0, 1);
  c.step_limit = static_cast<int>(yaml::boundedInt(root, "step_limit", c.step_limit, 1, 1000));
  c.classes = readClassList(root, known_classes);
  c.policies = nameList(root, "policies", known_policies, "policy", c.policies);
  c.segmenters = nameList(root, "segmenters", known_segmenters, "segmenter", c.segmenters);
  readDepthNoise(root, c.noise);
  c.arrangements = readArrangements(root);
  return c;
}

}  // namespace pilepick
