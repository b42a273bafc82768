#include "pilepick/config/decision_eval_config.h"

#include <algorithm>

#include "class_list.h"
#include "arrangements_field.h"
#include "depth_noise_field.h"
#include "pilepick/config/yaml_field.h"

namespace pilepick {

DecisionEvalConfig loadDecisionEvalConfig(const std::string& path, const std::vector<std::string>& known_classes,
                                          const std::vector<std::string>& segmenters) {
  const yaml::Field root = yaml::Field::load(path);
  root.requireMapWith({"name", "piles", "first_pile", "objects", "classes", "seed", "hidden_target_share", "camera_max_tilt_deg", "segmenters", "model", "score", "mask_threshold", "seen_threshold", "mask_reach_px", "wanted_score", "second_look_below", "on_target_score", "blocking_models", "gripper", "noise", "arrangements"});
  DecisionEvalConfig c;
  c.name = root.require("name").asString();
  c.piles = static_cast<int>(yaml::boundedInt(root, "piles", c.piles, 1, kMaxDecisionEvalPiles));
  c.first_pile = static_cast<int>(yaml::boundedInt(root, "first_pile", c.first_pile, 0, kMaxDecisionEvalPiles));
  c.objects = static_cast<int>(yaml::boundedInt(root, "objects", c.objects, 1, 100));
  c.seed = static_cast<std::uint64_t>(yaml::boundedInt(root, "seed", 0, 0, 1L << 62));
  c.hidden_target_share = yaml::boundedDouble(root, "hidden_target_share", c.hidden_target_share, 0, 1);
  c.camera_max_tilt_deg = yaml::boundedDouble(root, "camera_max_tilt_deg", c.camera_max_tilt_deg, 0, 45);
  c.score_threshold = yaml::optionalBoundedDouble(root, "score", 0, 1);
  c.wanted_score = yaml::optionalBoundedDouble(root, "wanted_score", 0, 1);
  c.second_look_below = yaml::optionalBoundedDouble(root, "second_look_below", 0, 1);
  c.on_target_score = yaml::optionalBoundedDouble(root, "on_target_score", 0, 1);
  c.mask_threshold = yaml::optionalBoundedDouble(root, "mask_threshold", 0.01, 0.99);
  c.seen_threshold = yaml::optionalBoundedDouble(root, "seen_threshold", 0.01, 1);
  c.mask_reach_px = static_cast<int>(yaml::boundedInt(root, "mask_reach_px", c.mask_reach_px, 0, 50));
  c.model = root.getString("model", "");
  c.gripper = root.getString("gripper", c.gripper);
  readDepthNoise(root, c.noise);
  c.arrangements = readArrangements(root);
  c.classes = readClassList(root, known_classes);
  if (root.has("segmenters")) {
    const yaml::Field list = root["segmenters"];
    list.requireSequence();
    if (list.size() == 0) list.fail("no segmenters");
    c.segmenters.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string s = list[i].asOneOf(segmenters, "segmenter");
      if (std::find(c.segmenters.begin(), c.segmenters.end(), s) != c.segmenters.end())
        list[i].fail("segmenter '" + s + "' listed twice");
      c.segmenters.push_back(s);
    }
  }
  if (root.has("blocking_models")) {
    const yaml::Field models = root["blocking_models"];
    models.requireMapWith({"oracle", "net"});
    for (const char* s : {"oracle", "net"})
      if (models.has(s)) c.blocking_models[s] = models[s].asString();
  }
  return c;
}

}  // namespace pilepick
