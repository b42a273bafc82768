#include "pilepick/dataset/coco_amodal_reader.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>

#include <nlohmann/json.hpp>

#include "pilepick/core/error.h"
#include "pilepick/viz/png.h"
#include "json_io.h"

namespace pilepick {
using nlohmann::json;

std::vector<GtImage> readCocoAmodal(const std::string& path) {
  const json j = readJsonFile(path);
  if (!j.is_object() || !j.contains("images") || !j.contains("annotations"))
    throw InputError(path, "", "not a COCO file (needs images and annotations)");
  std::vector<GtImage> images;
  std::map<long, std::size_t> index;
  try {
    for (std::size_t i = 0; i < j["images"].size(); ++i) {
      const json& im = j["images"][i];
      GtImage g;
      g.id = im.at("id").get<long>();
      g.file_name = im.at("file_name").get<std::string>();
      g.depth_file_name = im.value("depth_file_name", "");
      g.width = im.at("width").get<int>();
      g.height = im.at("height").get<int>();
      g.depth_scale = im.value("depth_scale", 0.1);
      if (g.width <= 0 || g.height <= 0 || g.width > 8192 || g.height > 8192)
        throw InputError(path, "images[" + std::to_string(i) + "]", "bad image size");
      if (index.count(g.id))
        throw InputError(path, "images[" + std::to_string(i) + "].id", "image id " + std::to_string(g.id) + " given twice");
      index[g.id] = images.size();
      images.push_back(std::move(g));
    }
    for (std::size_t i = 0; i < j["annotations"].size(); ++i) {
      const json& a = j["annotations"][i];
      const std::string f = "annotations[" + std::to_string(i) + "]";
      const auto it = index.find(a.at("image_id").get<long>());
      if (it == index.end()) throw InputError(path, f + ".image_id", "no such image");
      GtImage& g = images[it->second];
      GtObject o;
      o.id = a.value("id", 0L);
      o.class_id = a.at("category_id").get<int>();
      o.full = readRleJson(a.at("segmentation"), path, f + ".segmentation", g.height, g.width);
      if (a.contains("visible_mask")) o.visible = readRleJson(a["visible_mask"], path, f + ".visible_mask", g.height, g.width);
      o.ignore = a.value("ignore", 0) != 0 || a.value("iscrowd", 0) != 0;
      g.objects.push_back(std::move(o));
    }
  } catch (const json::exception& e) {
    throw InputError(path, "", std::string("malformed COCO file (") + e.what() + ")");
  }
  return images;
}

Image<std::uint8_t> loadRgb(const GtImage& image, const std::string& root) {
  Image<std::uint8_t> rgb = readPng(root + "/" + image.file_name);
  if (rgb.channels != 3 || rgb.width != image.width || rgb.height != image.height)
    throw InputError(root + "/" + image.file_name, "", "not an RGB image of the annotated size");
  return rgb;
}

Image<float> loadDepth(const GtImage& image, const std::string& root) {
  if (image.depth_file_name.empty()) return {};
  const Image<std::uint16_t> raw = readPng16(root + "/" + image.depth_file_name);
  if (raw.width != image.width || raw.height != image.height)
    throw InputError(root + "/" + image.depth_file_name, "", "depth image differs in size from the RGB image");
  Image<float> depth(raw.width, raw.height, 1, std::numeric_limits<float>::quiet_NaN());
  for (std::size_t i = 0; i < raw.data.size(); ++i)
    if (raw.data[i]) depth.data[i] = static_cast<float>(raw.data[i] * image.depth_scale / 1000.0);
  return depth;
}

}  // namespace pilepick
