#include "pilepick/pipeline/view_job.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"
#include "pilepick/core/label_palette.h"
#include "pilepick/fusion/pcd_reader.h"
#include "pilepick/occupancy/octree_file.h"
#include "pilepick/pipeline/perception_reader.h"
#include "pilepick/pipeline/plan_file.h"
#include "pilepick/scene/scene.h"
#include "pilepick/sensor/view_renderer.h"
#include "pilepick/viz/path_drawing.h"
#include "pilepick/viz/png.h"
#include "pilepick/viz/view_page.h"
#include "pilepick/viz/view_sheet.h"
#include "json_reader.h"

namespace pilepick {
namespace {

namespace fs = std::filesystem;

enum class InputKind { Octree, Cloud, Perception, Plan };

InputKind kindOf(const std::string& input) {
  std::error_code ec;
  if (fs::is_directory(input, ec)) return InputKind::Perception;
  std::ifstream in(input, std::ios::binary);
  if (!in) throw InputError(input, "", "cannot open file");
  std::string head(64, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.empty()) throw InputError(input, "", "empty file");
  if (head.rfind("# Octomap", 0) == 0) return InputKind::Octree;
  if (head.rfind("# .PCD", 0) == 0 || head.rfind("VERSION", 0) == 0 || head.rfind("FIELDS", 0) == 0)
    return InputKind::Cloud;
  const std::size_t first = head.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && head[first] == '{') return InputKind::Plan;
  throw InputError(input, "", "not an OctoMap (.bt, .ot), a PCD cloud, a perception folder or a plan.json");
}

std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0, double e = 0, double f = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d, e, f);
  return buf;
}

std::string boundsText(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return format("x %.3f..%.3f  y %.3f..%.3f  z %.3f..%.3f m", lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
}

// Low to high: the colours of the viridis map at five stops, interpolated.
Rgb heightColour(double t) {
  static constexpr double kStops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  Rgb c;
  for (int k = 0; k < 3; ++k) c[k] = static_cast<std::uint8_t>(std::lround(kStops[i][k] * (1 - f) + kStops[i + 1][k] * f));
  return c;
}

ViewTube edge(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Rgb& colour) {
  ViewTube t;
  t.points = {a.cast<float>(), b.cast<float>()};
  t.radius = 0.0015f;
  t.colour = colour;
  return t;
}

// The 12 edges of a box as tubes.
void addWireBox(const OrientedBox& box, const Rgb& colour, std::vector<ViewTube>& out) {
  Eigen::Vector3d corner[8];
  for (int k = 0; k < 8; ++k)
    corner[k] = box.center + box.rotation * Eigen::Vector3d((k & 1 ? 0.5 : -0.5) * box.size.x(),
                                                            (k & 2 ? 0.5 : -0.5) * box.size.y(),
                                                            (k & 4 ? 0.5 : -0.5) * box.size.z());
  for (int k = 0; k < 8; ++k)
    for (int bit : {1, 2, 4})
      if (!(k & bit)) out.push_back(edge(corner[k], corner[k | bit], colour));
}

// Everything read, before it becomes layers: plans are checked against the maps.
struct Loaded {
  struct Octree {
    std::string file;
    OctreeContents contents;
  };
  struct Folder {
    std::string dir;
    PerceptionFolder folder;
  };
  struct Plan {
    std::string file;
    PlanFile plan;
  };
  struct Cloud {
    std::string file;
    RecordedCloud cloud;
  };
  std::vector<Octree> octrees;
  std::vector<Folder> folders;
  std::vector<Plan> plans;
  std::vector<Cloud> clouds;
};

void checkPlan(const Loaded::Plan& p, double resolution, std::size_t occupied, const std::string& map) {
  if (!p.plan.occupied_voxels || !p.plan.resolution) return;
  const bool same_resolution = std::abs(*p.plan.resolution - resolution) <= 1e-6 * resolution;
  if (same_resolution && *p.plan.occupied_voxels == occupied) return;
  throw InputError(p.file, "occupancy_occupied_voxels",
                   "planned on a map of " + std::to_string(*p.plan.occupied_voxels) + " occupied voxels at " +
                       format("%.4g", *p.plan.resolution) + " m, but " + map + " holds " + std::to_string(occupied) +
                       " at " + format("%.4g", resolution) + " m: a plan for another scene");
}

Loaded load(const ViewJob& job) {
  if (job.inputs.empty()) throw InputError("view", "inputs", "nothing to draw: give an octree, a cloud, a folder or a plan");
  Loaded l;
  for (const std::string& input : job.inputs) {
    switch (kindOf(input)) {
      case InputKind::Octree: l.octrees.push_back({input, readOctreeFile(input, job.unknown)}); break;
      case InputKind::Perception: l.folders.push_back({input, readPerceptionFolder(input)}); break;
      case InputKind::Plan: l.plans.push_back({input, readPlanFile(input)}); break;
      case InputKind::Cloud: {
        Loaded::Cloud c{input, readPcd(input)};
        if (c.cloud.finite_points == 0) throw InputError(input, "points", "no finite point: nothing to draw");
        l.clouds.push_back(std::move(c));
        break;
      }
    }
  }
  for (const Loaded::Plan& p : l.plans) {
    for (const Loaded::Octree& o : l.octrees) checkPlan(p, o.contents.resolution, o.contents.occupied_voxels, o.file);
    for (const Loaded::Folder& f : l.folders)
      if (f.folder.occupancy)
        checkPlan(p, f.folder.occupancy->resolution(), f.folder.occupancy->counts().occupied, f.dir + "/occupancy.bt");
  }
  return l;
}

// The class of each segment in the segments.json beside `file` (perceive writes the .ot
// there), or nothing when there is none or it cannot be read: names are a courtesy.
std::vector<std::string> namesBeside(const std::string& file) {
  const fs::path segments = fs::path(file).parent_path() / "segments.json";
  std::error_code ec;
  if (!fs::is_regular_file(segments, ec)) return {};
  try {
    const json_reader::json j = json_reader::readJson(segments);
    std::vector<std::string> names;
    for (const auto& s : j.at("segments")) names.push_back(s.at("class").get<std::string>());
    return names;
  } catch (const std::exception&) {
    return {};
  }
}

// Segment names, from the perception folders given or beside an octree: label s of a .ot
// is its colour's index.
std::vector<std::string> labelTexts(const Loaded& l, std::size_t at_least) {
  std::vector<std::string> names;
  for (const Loaded::Octree& o : l.octrees) {
    const std::vector<std::string> beside = namesBeside(o.file);
    if (names.size() < beside.size()) names.resize(beside.size());
    for (std::size_t s = 0; s < beside.size(); ++s)
      if (names[s].empty()) names[s] = beside[s];
  }
  for (const Loaded::Folder& f : l.folders)
    for (std::size_t s = 0; s < f.folder.segments.size(); ++s) {
      if (names.size() <= s) names.resize(s + 1);
      if (names[s].empty()) names[s] = f.folder.segments[s].class_name;
    }
  if (names.size() < at_least) names.resize(at_least);
  std::vector<std::string> labels;
  for (std::size_t s = 0; s < names.size(); ++s)
    labels.push_back("segment " + std::to_string(s) + (names[s].empty() ? "" : ": " + names[s]));
  return labels;
}

void addOctree(const Loaded::Octree& o, ViewScene& scene, std::map<int, bool>& labels_used, bool& unlabelled,
               bool& by_height) {
  const OctreeContents& c = o.contents;
  ViewLayer occupied;
  occupied.name = "occupied";
  occupied.blocks.reserve(c.occupied.size());
  const double z0 = c.occupied_bounds.min.z(), z1 = c.occupied_bounds.max.z();
  for (const OctreeBlock& b : c.occupied) {
    ViewBlock k;
    k.centre = b.centre;
    k.size = b.size;
    const int label = c.coloured ? paletteIndex(b.colour) : -1;
    const bool grey = b.colour == labelColour(-1);
    if (c.coloured && (label >= 0 || grey)) {
      k.colour = b.colour;
      k.label = label;
      if (label >= 0) labels_used[label] = true;
      else unlabelled = true;
    } else if (c.coloured && b.colour != Rgb{255, 255, 255}) {
      k.colour = b.colour;  // someone else's colours: shown as they are
    } else {
      k.colour = heightColour(z1 > z0 ? (b.centre.z() - z0) / (z1 - z0) : 0.5);
      by_height = true;
    }
    occupied.blocks.push_back(k);
  }
  scene.layers.push_back(std::move(occupied));
  if (!c.unknown.empty()) {
    ViewLayer unknown;
    unknown.name = "unknown";
    unknown.opacity = 0.12f;
    for (const OctreeBlock& b : c.unknown) unknown.blocks.push_back({b.centre, b.size, Rgb{90, 110, 170}, -1});
    scene.layers.push_back(std::move(unknown));
  }
  const std::string name = fs::path(o.file).filename().string();
  scene.notes.push_back(name + ": " + c.type + ", resolution " + format("%.1f", 1000 * c.resolution) + " mm, " +
                        std::to_string(c.nodes) + " nodes, " + std::to_string(c.leaves) + " leaves");
  scene.notes.push_back("  occupied " + std::to_string(c.occupied_voxels) + " voxels in " +
                        std::to_string(c.occupied.size()) + " leaves, free " + std::to_string(c.free_voxels) +
                        " voxels" + (c.unknown.empty() ? "" : ", unknown in " + std::to_string(c.unknown.size()) + " cells"));
  scene.notes.push_back("  occupied bounds " + boundsText(c.occupied_bounds.min, c.occupied_bounds.max));
}

void addFolder(const Loaded::Folder& f, double point_size, ViewScene& scene, std::map<int, bool>& labels_used) {
  ViewLayer layer;
  layer.name = "segments";
  const Segments& segs = f.folder.segments;
  for (std::size_t s = 0; s < segs.size(); ++s) {
    const Rgb colour = labelColour(static_cast<int>(s));
    for (const Eigen::Vector3f& p : segs[s].points)
      layer.blocks.push_back({p, Eigen::Vector3f::Constant(static_cast<float>(point_size)), colour, static_cast<int>(s)});
    addWireBox(segs[s].full_box, colour, layer.tubes);
    labels_used[static_cast<int>(s)] = true;
  }
  scene.layers.push_back(std::move(layer));
  scene.notes.push_back(f.dir + ": " + std::to_string(segs.size()) + " segments" +
                        (f.folder.segmenter.empty() ? "" : " (" + f.folder.segmenter + " masks)") +
                        ", full boxes drawn");
}

void addCloud(const Loaded::Cloud& c, double point_size, ViewScene& scene, bool& by_height) {
  const Image<float>& pts = c.cloud.cloud;
  const bool rgb = !c.cloud.rgb.empty();
  float z0 = std::numeric_limits<float>::infinity(), z1 = -z0;
  for (std::size_t i = 0; i < pts.pixels(); ++i) {
    const float z = pts.data[3 * i + 2];
    if (std::isfinite(pts.data[3 * i]) && std::isfinite(pts.data[3 * i + 1]) && std::isfinite(z)) {
      z0 = std::min(z0, z);
      z1 = std::max(z1, z);
    }
  }
  ViewLayer layer;
  layer.name = "cloud";
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t i = 0; i < pts.pixels(); ++i) {
    const Eigen::Vector3f p(pts.data[3 * i], pts.data[3 * i + 1], pts.data[3 * i + 2]);
    if (!p.allFinite()) continue;
    lo = lo.cwiseMin(p.cast<double>());
    hi = hi.cwiseMax(p.cast<double>());
    ViewBlock k{p, Eigen::Vector3f::Constant(static_cast<float>(point_size)), {}, -1};
    if (rgb)
      k.colour = {c.cloud.rgb.data[3 * i], c.cloud.rgb.data[3 * i + 1], c.cloud.rgb.data[3 * i + 2]};
    else
      k.colour = heightColour(z1 > z0 ? (p.z() - z0) / (z1 - z0) : 0.5);
    layer.blocks.push_back(k);
  }
  by_height = by_height || !rgb;
  scene.layers.push_back(std::move(layer));
  scene.notes.push_back(fs::path(c.file).filename().string() + ": " + std::to_string(c.cloud.finite_points) +
                        " points of " + std::to_string(pts.pixels()) +
                        (pts.height > 1 ? " (organized " + std::to_string(pts.width) + "x" + std::to_string(pts.height) + ")" : "") +
                        ", " + boundsText(lo, hi));
}

void addPlan(const Loaded::Plan& p, ViewScene& scene) {
  scene.layers.push_back(pathLayer(p.plan.path, p.plan.gripper));
  const Path& path = p.plan.path;
  std::string line = fs::path(p.file).filename().string() + ": " + toString(path.action);
  if (path.segment >= 0)
    line += " of segment " + std::to_string(path.segment) + (p.plan.class_name.empty() ? "" : " (" + p.plan.class_name + ")");
  line += path.found ? ", " + std::to_string(path.waypoints.size()) + " waypoints" : ", no path: " + path.reason;
  scene.notes.push_back(line.substr(0, 120));
}

}  // namespace

ViewScene loadViewScene(const ViewJob& job) {
  if (!(job.point_size > 0) || job.point_size > 1)
    throw InputError("view", "point-size", "must be in (0, 1] m");
  const Loaded l = load(job);
  ViewScene scene;
  std::map<int, bool> labels_used;
  bool unlabelled = false, by_height = false;
  for (const auto& o : l.octrees) addOctree(o, scene, labels_used, unlabelled, by_height);
  for (const auto& c : l.clouds) addCloud(c, job.point_size, scene, by_height);
  for (const auto& f : l.folders) addFolder(f, job.point_size, scene, labels_used);
  for (const auto& p : l.plans) addPlan(p, scene);
  scene.labels = labelTexts(l, labels_used.empty() ? 0 : static_cast<std::size_t>(labels_used.rbegin()->first + 1));
  for (const auto& [label, used] : labels_used) scene.legend.push_back({labelColour(label), scene.labels[label]});
  if (unlabelled) scene.legend.push_back({labelColour(-1), "no segment (bin, table)"});
  if (by_height) {
    scene.legend.push_back({heightColour(0), "low"});
    scene.legend.push_back({heightColour(1), "high"});
  }
  if (!l.plans.empty()) {
    scene.legend.push_back({{0, 220, 255}, "free motion"});
    scene.legend.push_back({{255, 220, 0}, "approach"});
    scene.legend.push_back({{60, 255, 60}, "lift"});
    scene.legend.push_back({{255, 60, 255}, "transfer"});
    scene.legend.push_back({{255, 140, 0}, "sweep"});
  }
  std::string title;
  for (const std::string& input : job.inputs) title += (title.empty() ? "" : " + ") + fs::path(input).filename().string();
  scene.title = title.substr(0, 100);
  if (scene.bounds().isEmpty()) throw InputError(job.inputs.front(), "", "nothing visible to draw");
  return scene;
}

Image<std::uint8_t> renderViewSheet(const ViewScene& scene, const std::vector<std::string>& views, int width,
                                    int height, const std::optional<CameraModel>& camera, int threads) {
  std::vector<std::string> names = views;
  if (camera) names.push_back("camera");
  const SheetLayout layout = sheetLayout(names.size(), scene, width, height);
  std::vector<CameraModel> cameras = standardViews(scene.bounds(), views, layout.tile_width, layout.tile_height);
  if (camera) {
    // The camera's own intrinsics, scaled into the tile.
    CameraModel c = *camera;
    const double s = std::min(static_cast<double>(layout.tile_width) / c.width, static_cast<double>(layout.tile_height) / c.height);
    c.fx *= s, c.fy *= s;
    c.cx = c.cx * s + 0.5 * (layout.tile_width - s * c.width);
    c.cy = c.cy * s + 0.5 * (layout.tile_height - s * c.height);
    c.width = layout.tile_width;
    c.height = layout.tile_height;
    cameras.push_back(c);
  }
  const ViewRenderer renderer(scene);
  ViewRenderOptions options;
  options.threads = threads;
  std::vector<Image<std::uint8_t>> tiles;
  for (const CameraModel& c : cameras) tiles.push_back(renderer.render(c, options));
  return composeSheet(layout, tiles, names, scene);
}

void runViewJob(const ViewJob& job) {
  if (job.png.empty() && job.html.empty()) throw InputError("view", "out", "give --out view.png, --html view.html or both");
  if (job.width < 64 || job.height < 64 || job.width > 8192 || job.height > 8192)
    throw InputError("view", "size", "must be 64x64 to 8192x8192 px");
  std::optional<CameraModel> camera;
  if (!job.camera.empty()) camera = loadCamera(job.camera);
  for (const std::string& v : job.views)
    if (v != "top" && v != "front" && v != "side" && v != "iso")
      throw InputError("view", "views", "\"" + v + "\" is not a view (top, front, side, iso)");
  if (job.views.empty() && !camera) throw InputError("view", "views", "no view asked for");
  const ViewScene scene = loadViewScene(job);
  std::string png, html;
  if (!job.png.empty()) png = encodePng(renderViewSheet(scene, job.views, job.width, job.height, camera, job.threads));
  if (!job.html.empty()) html = encodeViewPage(scene);
  for (const auto& [file, bytes] : {std::pair{&job.png, &png}, {&job.html, &html}}) {
    if (file->empty()) continue;
    const fs::path parent = fs::path(*file).parent_path();
    if (!parent.empty()) fs::create_directories(parent);
    writeFileAtomically(*file, *bytes);
  }
}

}  // namespace pilepick
