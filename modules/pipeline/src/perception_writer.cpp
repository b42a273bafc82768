// writePerception: everything perceive found, as files programs and people read.
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "json_numbers.h"
#include "pilepick/core/atomic_file.h"
#include "pilepick/core/pcd_writer.h"
#include "pilepick/core/rle.h"
#include "pilepick/dataset/coco_results.h"
#include "pilepick/scene/scene.h"
#include "pilepick/pipeline/perceive_job.h"
#include "pilepick/pipeline/perception_json.h"
#include "pilepick/viz/graph_overlay.h"
#include "pilepick/viz/png.h"

namespace pilepick {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using json_numbers::matrix;
using json_numbers::number;
using json_numbers::vec;

json boxJson(const OrientedBox& b) {
  const Eigen::Quaterniond q = b.rotation.normalized();
  return {{"center", vec(b.center)}, {"size", vec(b.size)}, {"quaternion", json_numbers::quaternion(q)}};
}

json rleJsonOf(const Mask& m) {
  const Rle r = encodeRle(m);
  return {{"size", {r.height, r.width}}, {"counts", rleCountsToString(r.counts)}};
}

json binJson(const Bin& b) {
  return {{"inner_size", {b.inner_size.x(), b.inner_size.y()}}, {"wall_height", b.wall_height},
          {"wall_thickness", b.wall_thickness}, {"world_T_bin", matrix(b.pose)}};
}

std::string label(const Segment& s, std::size_t id) { return std::to_string(id) + " " + s.class_name; }

// Image for the overlay when the cloud came without colour: depth as grey.
Image<std::uint8_t> greyFromDepth(const Image<float>& cloud) {
  Image<std::uint8_t> out(cloud.width, cloud.height, 3, 0);
  float lo = INFINITY, hi = -INFINITY;
  for (std::size_t p = 0; p < cloud.pixels(); ++p)
    if (std::isfinite(cloud.data[3 * p + 2])) {
      lo = std::min(lo, cloud.data[3 * p + 2]);
      hi = std::max(hi, cloud.data[3 * p + 2]);
    }
  for (std::size_t p = 0; p < cloud.pixels(); ++p) {
    const float z = cloud.data[3 * p + 2];
    if (!std::isfinite(z) || hi <= lo) continue;
    const auto g = static_cast<std::uint8_t>(230 - 180 * (z - lo) / (hi - lo));
    for (int c = 0; c < 3; ++c) out.data[3 * p + c] = g;
  }
  return out;
}

}  // namespace

std::string encodeSegmentsJson(const Perception& p) {
  json segs = json::array();
  for (std::size_t i = 0; i < p.fusion.segments.size(); ++i) {
    const Segment& s = p.fusion.segments[i];
    json occluders = json::array(), occludees = json::array();
    for (const int k : p.fusion.graph.occluders(static_cast<int>(i))) occluders.push_back(k);
    for (const int k : p.fusion.graph.occludees(static_cast<int>(i))) occludees.push_back(k);
    segs.push_back({{"id", i},
                    {"class", s.class_name},
                    {"class_id", s.class_id},
                    {"score", number(s.score)},
                    {"visible_points", s.points.size()},
                    {"visible_pixels", countPixels(s.visible)},
                    {"full_pixels", countPixels(s.full)},
                    {"hidden_fraction", number(s.hidden_fraction)},
                    {"centroid", vec(s.centroid)},
                    {"top", vec(s.top)},
                    {"normal", vec(s.normal)},
                    {"box", boxJson(s.box)},
                    {"full_box", boxJson(s.full_box)},
                    {"occluders", occluders},
                    {"occludees", occludees},
                    {"uncovered", p.fusion.graph.uncovered(static_cast<int>(i))},
                    {"mask", rleJsonOf(s.full)},
                    {"visible_mask", rleJsonOf(s.visible)}});
  }
  const CameraModel& c = p.camera;
  json out = {{"source", fs::path(p.source).filename().string()},
              {"segmenter", p.segmenter},
              {"camera",
               {{"width", c.width}, {"height", c.height}, {"fx", c.fx}, {"fy", c.fy}, {"cx", c.cx}, {"cy", c.cy},
                {"near", c.near}, {"far", c.far}, {"world_T_camera", matrix(c.pose)}}},
              {"bounds", {{"min", vec(p.bounds.min)}, {"max", vec(p.bounds.max)}}},
              {"bin", p.bin ? binJson(*p.bin) : json(nullptr)},
              {"segments", segs}};
  if (!p.input_note.empty()) out["input"] = p.input_note;
  if (!p.wanted.empty()) out["target"] = p.wanted;
  if (!p.second_look.empty()) out["second_look"] = p.second_look;
  if (p.support) {
    const SupportPlane& s = *p.support;
    out["camera_pose_estimate"] = {{"from", "support plane"},
                                   {"normal_in_camera", vec(s.normal)},
                                   {"offset", number(s.offset)},
                                   {"inliers", s.inliers},
                                   {"scored_points", s.scored},
                                   {"residual", number(s.residual)}};
  }
  return out.dump(1) + "\n";
}

std::string encodeOcclusionJson(const Perception& p) {
  json nodes = json::array(), edges = json::array(), uncovered = json::array();
  for (std::size_t i = 0; i < p.fusion.segments.size(); ++i) {
    nodes.push_back({{"id", i}, {"class", p.fusion.segments[i].class_name}});
    if (p.fusion.graph.uncovered(static_cast<int>(i))) uncovered.push_back(i);
  }
  for (const OcclusionEdge& e : p.fusion.graph.edges)
    edges.push_back({{"occluder", e.occluder},
                     {"occludee", e.occludee},
                     {"overlap_px", e.overlap_px},
                     {"occluder_front_px", e.occluder_front_px},
                     {"occludee_front_px", e.occludee_front_px},
                     {"depth_gap", number(e.depth_gap)},
                     {"ambiguous", e.ambiguous}});
  return json({{"nodes", nodes}, {"edges", edges}, {"uncovered", uncovered}}).dump(1) + "\n";
}

namespace {

// A DOT string's contents: a quote or a backslash in a class name would end it or escape
// what follows.
std::string dotQuoted(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

}  // namespace

std::string encodeOcclusionDot(const Perception& p) {
  std::ostringstream s;
  s << "digraph occlusion {\n  // A -> B: A covers part of B\n  node [shape=box];\n";
  for (std::size_t i = 0; i < p.fusion.segments.size(); ++i)
    s << "  n" << i << " [label=\"" << dotQuoted(label(p.fusion.segments[i], i)) << "\"];\n";
  for (const OcclusionEdge& e : p.fusion.graph.edges) {
    s << "  n" << e.occluder << " -> n" << e.occludee << " [label=\"" << e.occluder_front_px << " px";
    if (std::isfinite(e.depth_gap)) s << ", " << std::lround(e.depth_gap * 1000) << " mm";
    s << "\"" << (e.ambiguous ? ", style=dashed" : "") << "];\n";
  }
  s << "}\n";
  return s.str();
}

void writePerception(const Perception& p, const OccupancyMap& occupancy, const std::string& out) {
  const fs::path dir = out;
  fs::create_directories(dir);
  std::vector<LabelledPoint> points;
  std::vector<OverlayInstance> overlay;
  for (std::size_t i = 0; i < p.fusion.segments.size(); ++i) {
    const Segment& s = p.fusion.segments[i];
    const auto colour = instanceColour(i);
    for (std::size_t k = 0; k < s.points.size(); ++k) {
      LabelledPoint lp;
      lp.position = s.points[k];
      lp.normal = s.normals[k];
      lp.rgb[0] = colour[0];
      lp.rgb[1] = colour[1];
      lp.rgb[2] = colour[2];
      lp.label = static_cast<std::uint32_t>(i + 1);
      points.push_back(lp);
    }
    overlay.push_back({s.full, s.visible, label(s, i)});
  }
  // The inputs as fused, so the same run can be repeated from this folder alone.
  std::vector<PredictionRecord> records;
  for (const Instance& inst : p.instances) {
    PredictionRecord r;
    r.category_id = inst.class_id;
    r.score = inst.score;
    r.mask = encodeRle(inst.full);
    if (!inst.visible.empty()) r.visible = encodeRle(inst.visible);
    records.push_back(std::move(r));
  }
  writeFileAtomically(dir / "instances.json", encodeCocoResults(records));
  writeFileAtomically(dir / "cloud.pcd", encodePcd(p.cloud, p.rgb.empty() ? nullptr : &p.rgb));
  writeFileAtomically(dir / "camera.yaml", encodeCamera(p.camera));
  writeFileAtomically(dir / "segments.pcd", encodeLabelledPcd(points, p.camera.pose));
  occupancy.writeBt(dir / "occupancy.bt");
  occupancy.writeOt(dir / "occupancy.ot");
  const Image<std::uint8_t> background = p.rgb.empty() ? greyFromDepth(p.cloud) : p.rgb;
  writeFileAtomically(dir / "overlay.png", encodePng(drawOcclusionGraph(background, overlay, p.fusion.graph)));
  writeFileAtomically(dir / "occlusion.json", encodeOcclusionJson(p));
  writeFileAtomically(dir / "occlusion.dot", encodeOcclusionDot(p));
  // Last: a folder holding segments.json is complete.
  writeFileAtomically(dir / "segments.json", encodeSegmentsJson(p));
}

}  // namespace pilepick
