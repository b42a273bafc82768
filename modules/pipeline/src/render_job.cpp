#include "pilepick/pipeline/render_job.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "pilepick/core/atomic_file.h"
#include "pilepick/core/file_names.h"
#include "pilepick/core/pcd_writer.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/viz/overlay.h"
#include "pilepick/viz/png.h"

namespace pilepick {
namespace {

std::string indexName(std::size_t i) { return padded6(static_cast<long>(i)) + ".png"; }

nlohmann::json boxJson(const PixelBox& b) { return {b.x, b.y, b.width, b.height}; }

}  // namespace

std::string encodeFrameJson(const Frame& frame, const std::string& scene_name) {
  const CameraModel& c = frame.camera;
  nlohmann::json pose = nlohmann::json::array();
  const Eigen::Matrix4d m = c.pose.matrix();
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) pose.push_back(m(r, k));
  nlohmann::json j;
  j["scene"] = scene_name;
  j["camera"] = {{"width", c.width}, {"height", c.height}, {"fx", c.fx}, {"fy", c.fy}, {"cx", c.cx},
                 {"cy", c.cy},       {"near", c.near},     {"far", c.far}, {"depth_scale_mm", 1.0},
                 {"world_T_camera", pose}, {"noise", c.noise.enabled}};
  j["objects"] = nlohmann::json::array();
  for (std::size_t i = 0; i < frame.objects.size(); ++i) {
    const FrameObject& o = frame.objects[i];
    const Mask visible = frame.visibleMask(i);
    const std::size_t all = countPixels(o.full), vis = countPixels(visible);
    j["objects"].push_back({{"index", i},
                            {"class", o.class_name},
                            {"class_id", o.class_id},
                            {"mask", "mask/" + indexName(i)},
                            {"mask_visib", "mask_visib/" + indexName(i)},
                            {"px_count_all", all},
                            {"px_count_visib", vis},
                            {"visib_fract", all ? static_cast<double>(vis) / all : 0.0},
                            {"bbox_obj", boxJson(boundingBox(o.full))},
                            {"bbox_visib", boxJson(boundingBox(visible))}});
  }
  return j.dump(2) + "\n";
}

void writeFrame(const Frame& frame, const std::filesystem::path& out, const std::string& scene_name,
                const RenderOutputs& what) {
  writeFileAtomically(out / "rgb.png", encodePng(frame.rgb));
  Image<std::uint16_t> depth_mm(frame.depth.width, frame.depth.height, 1, 0);
  for (std::size_t i = 0; i < depth_mm.data.size(); ++i) {
    const float z = frame.depth.data[i];
    if (std::isfinite(z)) depth_mm.data[i] = static_cast<std::uint16_t>(std::clamp(std::lround(z * 1000.0), 0L, 65535L));
  }
  writeFileAtomically(out / "depth.png", encodePng16(depth_mm));
  // So that depth.png and rgb.png read back as a recorded frame: perceive --depth --rgb --camera.
  writeFileAtomically(out / "camera.yaml", encodeCamera(frame.camera));
  writeFileAtomically(out / "visible.png", encodePng16(frame.visible));
  if (what.pcd) writeFileAtomically(out / "cloud.pcd", encodePcd(frame.cloud, &frame.rgb));
  std::vector<OverlayInstance> overlay;
  for (std::size_t i = 0; i < frame.objects.size(); ++i) {
    Mask visible = frame.visibleMask(i);
    writeFileAtomically(out / "mask" / indexName(i), encodePng(maskTo255(frame.objects[i].full)));
    writeFileAtomically(out / "mask_visib" / indexName(i), encodePng(maskTo255(visible)));
    overlay.push_back({frame.objects[i].full, std::move(visible), frame.objects[i].class_name});
  }
  if (what.overlay) writeFileAtomically(out / "overlay.png", encodePng(drawOverlay(frame.rgb, overlay)));
  // frame.json last: its presence says the folder is complete.
  writeFileAtomically(out / "frame.json", encodeFrameJson(frame, scene_name));
}

Frame renderSceneFile(const std::string& scene_path, const std::string& catalog_path,
                      const std::filesystem::path& out, const RenderOptions& options) {
  const Catalog catalog = Catalog::load(catalog_path);
  const Scene scene = loadScene(scene_path, catalog);
  RenderOptions all = options;
  all.masks = all.rgb = true;
  Frame frame = renderScene(scene, catalog, all);
  writeFrame(frame, out, std::filesystem::path(scene_path).filename().string());
  return frame;
}

}  // namespace pilepick
