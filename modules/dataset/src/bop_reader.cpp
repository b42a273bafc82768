#include "pilepick/dataset/bop_reader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "pilepick/core/error.h"
#include "pilepick/core/file_names.h"
#include "pilepick/core/rle.h"
#include "pilepick/viz/png.h"
#include "json_io.h"

namespace pilepick {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool sceneFolder(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.size() == 6 && std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isdigit(c); }) &&
         fs::is_regular_file(p / "scene_gt.json");
}

// A 0/255 mask PNG of the image's size as a run-length mask.
Rle maskOf(const fs::path& file, int width, int height) {
  const Image<std::uint8_t> png = readPng(file.string());
  if (png.width != width || png.height != height)
    throw InputError(file.string(), "size", "mask is " + std::to_string(png.width) + "x" + std::to_string(png.height) +
                                                ", the image " + std::to_string(width) + "x" + std::to_string(height));
  Mask m(width, height, 1, 0);
  for (std::size_t p = 0; p < m.pixels(); ++p) m.data[p] = png.data[p * png.channels] > 127;
  return encodeRle(m);
}

double configuredMinVisible(const fs::path& split) {
  const fs::path info = split.parent_path() / "dataset_info.json";
  if (!fs::is_regular_file(info)) return 0;
  const json j = readJsonFile(info.string());
  if (j.contains("config") && j["config"].contains("min_visible_fraction") && j["config"]["min_visible_fraction"].is_number())
    return j["config"]["min_visible_fraction"].get<double>();
  return 0;
}

}  // namespace

bool isBopSplit(const std::string& dir) {
  if (!fs::is_directory(dir)) return false;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && sceneFolder(e.path())) return true;
  return false;
}

std::vector<GtImage> readBopSplit(const std::string& dir, double min_visible_fraction) {
  const fs::path split = fs::absolute(dir).lexically_normal();
  if (!isBopSplit(split.string())) throw InputError(dir, "", "not a BOP split folder (scene folders NNNNNN with scene_gt.json)");
  if (min_visible_fraction < 0) min_visible_fraction = configuredMinVisible(split);
  std::vector<fs::path> scenes;
  for (const auto& e : fs::directory_iterator(split))
    if (e.is_directory() && sceneFolder(e.path())) scenes.push_back(e.path());
  std::sort(scenes.begin(), scenes.end());
  std::vector<GtImage> images;
  for (const fs::path& scene : scenes) {
    const long scene_id = std::stol(scene.filename().string());
    const std::string gt_file = (scene / "scene_gt.json").string(), info_file = (scene / "scene_gt_info.json").string(),
                      camera_file = (scene / "scene_camera.json").string();
    const json gt = readJsonFile(gt_file);
    const json info = fs::exists(info_file) ? readJsonFile(info_file) : json::object();
    const json cameras = fs::exists(camera_file) ? readJsonFile(camera_file) : json::object();
    if (!gt.is_object()) throw InputError(gt_file, "", "not an object of images");
    std::vector<long> ids;
    for (const auto& [key, value] : gt.items()) {
      try {
        ids.push_back(std::stol(key));
      } catch (const std::exception&) {
        throw InputError(gt_file, key, "not an image id");
      }
    }
    std::sort(ids.begin(), ids.end());
    for (const long im : ids) {
      const std::string key = std::to_string(im), name = padded6(im);
      const std::string field = key + ".";
      GtImage g;
      g.id = scene_id * 1000000 + im;
      const std::string rel = scene.filename().string();
      g.file_name = rel + "/rgb/" + name + (fs::exists(scene / "rgb" / (name + ".png")) ? ".png" : ".jpg");
      if (!fs::exists(split / g.file_name)) throw InputError(scene.string(), "rgb", "no colour image " + name);
      if (fs::exists(scene / "depth" / (name + ".png"))) g.depth_file_name = rel + "/depth/" + name + ".png";
      const json cam = cameras.contains(key) ? cameras[key] : json::object();
      g.depth_scale = cam.value("depth_scale", 1.0);
      if (cam.contains("width") && cam.contains("height")) {
        g.width = cam["width"].get<int>();
        g.height = cam["height"].get<int>();
      } else {
        const Image<std::uint8_t> rgb = readPng((split / g.file_name).string());
        g.width = rgb.width;
        g.height = rgb.height;
      }
      if (g.width <= 0 || g.height <= 0 || g.width > 8192 || g.height > 8192)
        throw InputError(camera_file, field + "width/height", "bad image size");
      const json& objects = gt[key];
      if (!objects.is_array()) throw InputError(gt_file, key, "not a list of objects");
      const json infos = info.contains(key) ? info[key] : json::array();
      for (std::size_t k = 0; k < objects.size(); ++k) {
        const std::string of = field + std::to_string(k);
        if (!objects[k].contains("obj_id") || !objects[k]["obj_id"].is_number_integer())
          throw InputError(gt_file, of + ".obj_id", "missing or not an integer");
        const std::string mask_name = name + "_" + padded6(static_cast<long>(k)) + ".png";
        GtObject o;
        o.id = g.id * 1000 + static_cast<long>(k) + 1;
        o.class_id = objects[k]["obj_id"].get<int>();
        o.full = maskOf(scene / "mask" / mask_name, g.width, g.height);
        o.visible = maskOf(scene / "mask_visib" / mask_name, g.width, g.height);
        if (rleArea(o.full) == 0) continue;  // outside the view: nothing to segment
        o.ignore = static_cast<double>(rleArea(o.visible)) < min_visible_fraction * g.width * g.height;
        if (k < infos.size() && infos[k].contains("px_count_visib") && infos[k]["px_count_visib"].is_number())
          o.ignore = infos[k]["px_count_visib"].get<double>() < min_visible_fraction * g.width * g.height;
        g.objects.push_back(std::move(o));
      }
      images.push_back(std::move(g));
    }
  }
  if (images.empty()) throw InputError(dir, "", "no images in the split's scene_gt.json files");
  return images;
}

}  // namespace pilepick
