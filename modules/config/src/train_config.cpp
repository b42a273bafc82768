#include "pilepick/config/train_config.h"

#include "pilepick/config/yaml_field.h"

namespace pilepick {

TrainConfig loadTrainConfig(const std::string& path) {
  const yaml::Field root = yaml::Field::load(path);
  root.requireMapWith({"name", "dataset", "annotation", "input", "input_size", "width", "epochs", "batch",
                       "learning_rate", "weight_decay", "seed", "model", "checkpoint", "max_images", "init",
                       "mask_occluded_weight", "seen_head", "seen_head_only", "seen_pixels"});
  TrainConfig c;
  c.name = root.require("name").asString();
  // One COCO file, or a list of them trained on as one set.
  const yaml::Field dataset = root.require("dataset");
  if (dataset.isSequence()) {
    if (dataset.size() == 0) dataset.fail("must name at least one COCO-amodal file");
    for (std::size_t i = 0; i < dataset.size(); ++i) c.datasets.push_back(dataset[i].asString());
  } else {
    c.datasets.push_back(dataset.asString());
  }
  c.annotation = root.getString("annotation", c.annotation);
  if (c.annotation != "full" && c.annotation != "visible") root["annotation"].fail("must be full or visible");
  c.input = root.getString("input", c.input);
  if (c.input != "rgb" && c.input != "depth" && c.input != "rgbd") root["input"].fail("must be rgb, depth or rgbd");
  if (root.has("input_size")) {
    const auto s = root["input_size"].asDoubles<2>();
    // At least two cells at the network's coarsest stride (32): batch norm cannot train on
    // one value per channel, which a last batch of one image would otherwise give it.
    if (s[0] < 64 || s[1] < 32 || s[0] > 2048 || s[1] > 2048 || static_cast<int>(s[0]) % 32 || static_cast<int>(s[1]) % 16)
      root["input_size"].fail("must be [width, height], width in 64..2048 a multiple of 32, height in 32..2048 a multiple of 16");
    c.input_width = static_cast<int>(s[0]);
    c.input_height = static_cast<int>(s[1]);
  }
  auto bounded = [&](const char* key, long fallback, long lo, long hi) {
    const long v = root.getInt(key, fallback);
    if (v < lo || v > hi) root[key].fail("must be in " + std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<int>(v);
  };
  c.width = bounded("width", c.width, 8, 256);
  c.epochs = bounded("epochs", c.epochs, 1, 10000);
  c.batch = bounded("batch", c.batch, 1, 512);
  c.max_images = bounded("max_images", c.max_images, 0, 100000000);
  c.learning_rate = root.getDouble("learning_rate", c.learning_rate);
  if (c.learning_rate <= 0 || c.learning_rate > 1) root["learning_rate"].fail("must be in (0, 1]");
  c.weight_decay = root.getDouble("weight_decay", c.weight_decay);
  if (c.weight_decay < 0) root["weight_decay"].fail("must not be negative");
  c.mask_occluded_weight = root.getDouble("mask_occluded_weight", c.mask_occluded_weight);
  if (!(c.mask_occluded_weight >= 1 && c.mask_occluded_weight <= 100)) root["mask_occluded_weight"].fail("must be in 1..100");
  c.seen_head = root.getBool("seen_head", c.seen_head);
  c.seen_head_only = root.getBool("seen_head_only", c.seen_head_only);
  if (c.seen_head_only && !c.seen_head) root["seen_head_only"].fail("needs seen_head: true");
  c.seen_pixels = root.getBool("seen_pixels", c.seen_pixels);
  if (c.seen_pixels && !c.seen_head) root["seen_pixels"].fail("needs seen_head: true");
  c.seed = static_cast<std::uint64_t>(bounded("seed", 0, 0, 2147483647));
  c.model = root.require("model").asString();
  c.checkpoint = root.getString("checkpoint", c.model + ".ckpt");
  c.init = root.getString("init", "");
  if (c.seen_head_only && c.init.empty()) root["seen_head_only"].fail("needs init: the model whose seen head it trains");
  return c;
}

}  // namespace pilepick
