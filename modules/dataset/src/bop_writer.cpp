#include "pilepick/dataset/bop_writer.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "pilepick/core/atomic_file.h"
#include "pilepick/core/file_names.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/mesh_io.h"
#include "pilepick/viz/png.h"
#include "json_io.h"

namespace pilepick {
namespace {

using nlohmann::json;

json box(const PixelBox& b) { return {b.x, b.y, b.width, b.height}; }

json rotation(const Eigen::Matrix3d& r) {
  json j = json::array();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) j.push_back(r(a, b));
  return j;
}

json translationMm(const Eigen::Vector3d& t) { return {t.x() * 1000, t.y() * 1000, t.z() * 1000}; }

Image<std::uint8_t> maskImage(const Rle& r) { return maskTo255(decodeRle(r)); }

}  // namespace

std::string writeBopScene(const std::filesystem::path& dir, const std::string& relative_dir, int scene_id,
                          const std::vector<AnnotatedView>& views, long first_image_id) {
  json scene_camera = json::object(), scene_gt = json::object(), scene_gt_info = json::object();
  json images = json::array(), annotations = json::array();
  for (std::size_t v = 0; v < views.size(); ++v) {
    const Frame& f = views[v].frame;
    const std::string im = padded6(static_cast<long>(v));
    writeFileAtomically(dir / "rgb" / (im + ".png"), encodePng(f.rgb));
    Image<std::uint16_t> depth(f.depth.width, f.depth.height, 1, 0);
    for (std::size_t i = 0; i < depth.data.size(); ++i)
      if (std::isfinite(f.depth.data[i]))
        depth.data[i] = static_cast<std::uint16_t>(std::clamp(std::lround(f.depth.data[i] * 1000 / kBopDepthScale), 0L, 65535L));
    writeFileAtomically(dir / "depth" / (im + ".png"), encodePng16(depth));
    const CameraModel& c = f.camera;
    const Eigen::Isometry3d camera_T_world = c.pose.inverse();
    scene_camera[std::to_string(v)] = {{"cam_K", {c.fx, 0.0, c.cx, 0.0, c.fy, c.cy, 0.0, 0.0, 1.0}},
                                       {"cam_R_w2c", rotation(camera_T_world.linear())},
                                       {"cam_t_w2c", translationMm(camera_T_world.translation())},
                                       {"depth_scale", kBopDepthScale},
                                       {"width", c.width},
                                       {"height", c.height}};
    json gt = json::array(), info = json::array();
    const long image_id = first_image_id + static_cast<long>(v);
    images.push_back({{"id", image_id},
                      {"file_name", relative_dir + "/rgb/" + im + ".png"},
                      {"depth_file_name", relative_dir + "/depth/" + im + ".png"},
                      {"width", c.width},
                      {"height", c.height},
                      {"scene_id", scene_id},
                      {"view_id", v},
                      {"depth_scale", kBopDepthScale}});
    for (std::size_t k = 0; k < views[v].objects.size(); ++k) {
      const ObjectAnnotation& a = views[v].objects[k];
      const std::string gtid = im + "_" + padded6(static_cast<long>(k));
      writeFileAtomically(dir / "mask" / (gtid + ".png"), encodePng(maskImage(a.full)));
      writeFileAtomically(dir / "mask_visib" / (gtid + ".png"), encodePng(maskImage(a.visible)));
      gt.push_back({{"cam_R_m2c", rotation(a.camera_T_object.linear())},
                    {"cam_t_m2c", translationMm(a.camera_T_object.translation())},
                    {"obj_id", a.class_id}});
      info.push_back({{"bbox_obj", box(a.bbox_obj)},
                      {"bbox_visib", box(a.bbox_visib)},
                      {"px_count_all", a.px_count_all},
                      {"px_count_valid", a.px_count_valid},
                      {"px_count_visib", a.px_count_visib},
                      {"visib_fract", a.visib_fract}});
      if (a.px_count_all == 0) continue;  // outside the view: nothing to segment
      annotations.push_back({{"id", image_id * 1000 + static_cast<long>(k) + 1},
                             {"image_id", image_id},
                             {"category_id", a.class_id},
                             {"segmentation", rleJson(a.full)},
                             {"visible_mask", rleJson(a.visible)},
                             {"bbox", box(a.bbox_obj)},
                             {"visible_bbox", box(a.bbox_visib)},
                             {"area", a.px_count_all},
                             {"visible_area", a.px_count_visib},
                             {"occluded_rate", 1.0 - a.visib_fract},
                             // COCO's evaluator takes what to ignore from iscrowd alone: an
                             // ignored object is a crowd region there, so it scores as pilepick does.
                             {"iscrowd", a.ignore ? 1 : 0},
                             {"ignore", a.ignore ? 1 : 0},
                             {"scene_gt_index", k}});
    }
    scene_gt[std::to_string(v)] = gt;
    scene_gt_info[std::to_string(v)] = info;
  }
  writeFileAtomically(dir / "scene_camera.json", scene_camera.dump(1) + "\n");
  writeFileAtomically(dir / "scene_gt.json", scene_gt.dump(1) + "\n");
  writeFileAtomically(dir / "scene_gt_info.json", scene_gt_info.dump(1) + "\n");
  return json{{"images", images}, {"annotations", annotations}}.dump();
}

void writeBopCamera(const std::filesystem::path& root, const CameraModel& c) {
  writeFileAtomically(root / "camera.json", json{{"cx", c.cx}, {"cy", c.cy}, {"fx", c.fx}, {"fy", c.fy},
                                                 {"width", c.width}, {"height", c.height},
                                                 {"depth_scale", kBopDepthScale}}.dump(1) + "\n");
}

void writeBopModels(const std::filesystem::path& root, const CameraModel& c, const Catalog& catalog,
                    const std::vector<std::string>& class_names) {
  writeBopCamera(root, c);
  json info = json::object();
  std::vector<std::string> names = class_names;
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  for (const std::string& name : names) {
    const ObjectClass& cls = *catalog.find(name);
    const Eigen::AlignedBox3f b = bounds(cls.mesh);
    double diameter = 0;  // the largest distance between two vertices, in mm
    for (std::size_t i = 0; i < cls.mesh.vertices.size(); ++i)
      for (std::size_t j = i + 1; j < cls.mesh.vertices.size(); ++j)
        diameter = std::max(diameter, static_cast<double>((cls.mesh.vertices[i] - cls.mesh.vertices[j]).squaredNorm()));
    info[std::to_string(cls.id)] = {{"diameter", std::sqrt(diameter) * 1000},
                                    {"min_x", b.min().x() * 1000}, {"min_y", b.min().y() * 1000},
                                    {"min_z", b.min().z() * 1000}, {"size_x", b.sizes().x() * 1000},
                                    {"size_y", b.sizes().y() * 1000}, {"size_z", b.sizes().z() * 1000}};
    writeFileAtomically(root / "models" / ("obj_" + padded6(cls.id) + ".ply"), encodePly(cls.mesh, 1000));
  }
  writeFileAtomically(root / "models" / "models_info.json", info.dump(1) + "\n");
}

std::string mergeCocoAmodal(const std::vector<std::string>& fragments, const Catalog& catalog,
                            const std::vector<std::string>& class_names, const std::string& description) {
  json categories = json::array();
  for (const auto& cls : catalog.classes())
    if (std::find(class_names.begin(), class_names.end(), cls.name) != class_names.end())
      categories.push_back({{"id", cls.id}, {"name", cls.name}, {"supercategory", "object"}});
  json images = json::array(), annotations = json::array();
  for (const std::string& text : fragments) {
    const json f = json::parse(text);
    for (const auto& i : f.at("images")) images.push_back(i);
    for (const auto& a : f.at("annotations")) annotations.push_back(a);
  }
  const json coco = {{"info", {{"description", description}, {"version", "1.0"}}},
                     {"images", images},
                     {"annotations", annotations},
                     {"categories", categories}};
  return coco.dump() + "\n";
}

}  // namespace pilepick
