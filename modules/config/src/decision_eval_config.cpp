#include "pilepick/config/decision_eval_config.h"

#include <algorithm>

#include "class_list.h"
#include "pilepick/config/yaml_field.h"

namespace pilepick {

DecisionEvalConfig loadDecisionEvalConfig(const std::string& path, const std::vector<std::string>& known_classes,
                                          const std::vector<std::string>& segmenters) {
  const yaml::Field root = yaml::Field::load(path);
  root.requireMapWith({"name", "piles", "first_pile", "objects", "classes", "seed", "hidden_target_share", "camera_max_tilt_deg", "segmenters", "model", "score", "mask_threshold", "seen_threshold", "mask_reach_px", "wanted_score", "second_look_below", "blocking_models"});
  DecisionEvalConfig c;
  c.name = root.require("name").asString();
  c.piles = static_cast<int>(yaml::boundedInt(root, "piles", c.piles, 1, 100000));
  c.first_pile = static_cast<int>(yaml::boundedInt(root, "first_pile", c.first_pile, 0, 100000));
  c.objects = static_cast<int>(yaml::boundedInt(root, "objects", c.objects, 1, 100));
  c.seed = static_cast<std::uint64_t>(yaml::boundedInt(root, "seed", 0, 0, 1L << 62));
  c.hidden_target_share = yaml::boundedDouble(root, "hidden_target_share", c.hidden_target_share, 0, 1);
  c.camera_max_tilt_deg = yaml::boundedDouble(root, "camera_max_tilt_deg", c.camera_max_tilt_deg, 0, 45);
  c.score_threshold = yaml::boundedDouble(root, "score", c.score_threshold, 0, 1);
  if (root.has("wanted_score")) c.wanted_score = yaml::boundedDouble(root, "wanted_score", 0.15, 0, 1);
  if (root.has("second_look_below")) c.second_look_below = yaml::boundedDouble(root, "second_look_below", 0.3, 0, 1);
  if (root.has("mask_threshold")) c.mask_threshold = yaml::boundedDouble(root, "mask_threshold", 0.5, 0.01, 0.99);
  if (root.has("seen_threshold")) c.seen_threshold = yaml::boundedDouble(root, "seen_threshold", 0.5, 0.01, 1);
  c.mask_reach_px = static_cast<int>(yaml::boundedInt(root, "mask_reach_px", c.mask_reach_px, 0, 50));
  c.model = root.getString("model", "");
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
