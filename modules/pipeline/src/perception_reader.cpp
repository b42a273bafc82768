#include "pilepick/pipeline/perception_reader.h"

#include "pilepick/pipeline/perceive_job.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "pilepick/core/error.h"
#include "pilepick/core/rle.h"
#include "pilepick/fusion/fusion.h"
#include "pilepick/fusion/pcd_reader.h"
#include "json_reader.h"

namespace pilepick {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using json_reader::Reader;
using json_reader::readJson;

// The occupancy of the Z-depth `depth` with each voxel labelled by the segment whose
// visible mask holds the pixel that sees it, or hides it.
OccupancyMap labelledOccupancy(const Image<float>& depth, const PerceptionFolder& f, const Bounds3& bounds, double resolution) {
  OccupancyConfig cfg;
  cfg.resolution = resolution;
  return OccupancyMap::fromDepth(depth, f.camera, visibleOwners(f.segments, f.camera), bounds, cfg);
}

PerceptionFolder readFolder(const std::string& dir_name) {
  const fs::path dir = dir_name;
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "", "is not a folder");
  PerceptionFolder out;
  const fs::path seg_path = dir / "segments.json";
  const json s = readJson(seg_path);
  const Reader r{seg_path.string()};

  const json& cam = r.at(s, "camera", "");
  out.camera.width = static_cast<int>(r.number(cam, "width", "camera."));
  out.camera.height = static_cast<int>(r.number(cam, "height", "camera."));
  out.camera.fx = r.number(cam, "fx", "camera.");
  out.camera.fy = r.number(cam, "fy", "camera.");
  out.camera.cx = r.number(cam, "cx", "camera.");
  out.camera.cy = r.number(cam, "cy", "camera.");
  out.camera.near = r.number(cam, "near", "camera.");
  out.camera.far = r.number(cam, "far", "camera.");
  out.camera.pose = r.pose(cam, "world_T_camera", "camera.");
  if (out.camera.width <= 0 || out.camera.height <= 0 || out.camera.width > 8192 || out.camera.height > 8192)
    throw InputError(seg_path.string(), "camera.width", "image size must be in 1..8192");
  if (s.contains("segmenter") && s["segmenter"].is_string()) out.segmenter = s["segmenter"].get<std::string>();
  if (s.contains("target") && s["target"].is_string()) out.target = s["target"].get<std::string>();
  if (s.contains("second_look") && s["second_look"].is_string()) out.second_look = s["second_look"].get<std::string>();
  if (s.contains("bin") && !s["bin"].is_null()) {
    const json& b = s["bin"];
    Bin bin;
    const json& inner = r.at(b, "inner_size", "bin.");
    bin.inner_size = {inner.at(0).get<double>(), inner.at(1).get<double>()};
    bin.wall_height = r.number(b, "wall_height", "bin.");
    bin.wall_thickness = r.number(b, "wall_thickness", "bin.");
    bin.pose = r.pose(b, "world_T_bin", "bin.");
    out.bin = bin;
  }
  const json& segs = r.at(s, "segments", "");
  if (!segs.is_array()) throw InputError(seg_path.string(), "segments", "must be a list");
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const json& j = segs[i];
    const std::string where = "segments[" + std::to_string(i) + "].";
    Segment seg;
    seg.instance = static_cast<int>(i);
    const json& cls = r.at(j, "class", where);
    if (!cls.is_string()) throw InputError(seg_path.string(), where + "class", "must be a string");
    seg.class_name = cls.get<std::string>();
    seg.class_id = static_cast<int>(r.number(j, "class_id", where));
    seg.score = static_cast<float>(r.number(j, "score", where));
    seg.hidden_fraction = r.number(j, "hidden_fraction", where);
    seg.centroid = r.vec3(j, "centroid", where);
    seg.top = r.vec3(j, "top", where);
    seg.normal = r.vec3(j, "normal", where);
    seg.box = r.box(j, "box", where);
    seg.full_box = r.box(j, "full_box", where);
    seg.full = r.mask(j, "mask", where, out.camera);
    seg.visible = r.mask(j, "visible_mask", where, out.camera);
    out.segments.push_back(std::move(seg));
  }

  const fs::path pcd = dir / "segments.pcd";
  for (const LabelledPoint& p : readLabelledPcd(pcd)) {
    if (p.label == 0 || p.label > out.segments.size())
      throw InputError(pcd.string(), "label", "point labelled " + std::to_string(p.label) + ", but there are " +
                                                  std::to_string(out.segments.size()) + " segments");
    out.segments[p.label - 1].points.push_back(p.position);
    out.segments[p.label - 1].normals.push_back(p.normal);
  }

  const fs::path occ_path = dir / "occlusion.json";
  const json g = readJson(occ_path);
  const Reader gr{occ_path.string()};
  out.graph.size = static_cast<int>(out.segments.size());
  const json& edges = gr.at(g, "edges", "");
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const std::string where = "edges[" + std::to_string(k) + "].";
    OcclusionEdge e;
    e.occluder = static_cast<int>(gr.number(edges[k], "occluder", where));
    e.occludee = static_cast<int>(gr.number(edges[k], "occludee", where));
    for (const int id : {e.occluder, e.occludee})
      if (id < 0 || id >= out.graph.size)
        throw InputError(occ_path.string(), where + "occluder", "names segment " + std::to_string(id) + " of " +
                                                                    std::to_string(out.graph.size));
    e.overlap_px = static_cast<int>(gr.number(edges[k], "overlap_px", where));
    e.occluder_front_px = static_cast<int>(gr.number(edges[k], "occluder_front_px", where));
    e.occludee_front_px = static_cast<int>(gr.number(edges[k], "occludee_front_px", where));
    const json& gap = gr.at(edges[k], "depth_gap", where);
    e.depth_gap = gap.is_number() ? gap.get<double>() : NAN;
    e.ambiguous = gr.at(edges[k], "ambiguous", where).get<bool>();
    out.graph.edges.push_back(e);
  }

  Bounds3 bounds;
  const json& b = r.at(s, "bounds", "");
  bounds.min = r.vec3(b, "min", "bounds.");
  bounds.max = r.vec3(b, "max", "bounds.");
  if (fs::exists(dir / "occupancy.bt")) out.occupancy = OccupancyMap::readBt(dir / "occupancy.bt", bounds);
  if (fs::exists(dir / "cloud.pcd")) {
    RecordedCloud cloud = readPcd(dir / "cloud.pcd");
    if (cloud.cloud.width != out.camera.width || cloud.cloud.height != out.camera.height)
      throw InputError((dir / "cloud.pcd").string(), "WIDTH/HEIGHT", "differs from the camera of segments.json");
    out.rgb = std::move(cloud.rgb);
    out.depth = depthOfCloud(cloud.cloud);
    // The .bt keeps no segment labels. The cloud and the visible masks give them back, so
    // a grasp ignores its own object and names what stands in its way, as after perceive.
    if (out.occupancy)
      out.occupancy = out.occupancy->withLabelsOf(labelledOccupancy(out.depth, out, bounds, out.occupancy->resolution()));
  }
  return out;
}

}  // namespace

PerceptionFolder readPerceptionFolder(const std::string& dir) {
  try {
    return readFolder(dir);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(dir, "", std::string("a file does not hold what perceive writes: ") + e.what());
  }
}

}  // namespace pilepick
