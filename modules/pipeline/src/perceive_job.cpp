#include "pilepick/pipeline/perceive_job.h"

#include "mask_matching.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <utility>

#include "pilepick/core/error.h"
#include "pilepick/core/mesh.h"
#include "pilepick/core/rle.h"
#include "pilepick/dataset/coco_results.h"
#include "pilepick/fusion/cluster_segmenter.h"
#include "pilepick/fusion/pcd_reader.h"
#include "pilepick/pipeline/truth_ablation.h"
#include "pilepick/segment/net_segmenter.h"
#include "pilepick/pipeline/recorded_frame.h"
#include "pilepick/sensor/depth_camera.h"
#include "pilepick/viz/png.h"

namespace pilepick {
namespace {

namespace fs = std::filesystem;

// Masks from a COCO results file: the records of its one image (or of all, when they
// name one image), checked against the cloud's size and the catalog.
Instances instancesFromResults(const std::string& path, int width, int height, const Catalog& catalog, float min_score) {
  const std::vector<PredictionRecord> records = readCocoResults(path);
  Instances out;
  for (std::size_t k = 0; k < records.size(); ++k) {
    const PredictionRecord& r = records[k];
    const std::string field = "[" + std::to_string(k) + "]";
    if (r.image_id != records[0].image_id)
      throw InputError(path, field + ".image_id", "predictions for more than one image; give one image's");
    if (r.mask.width != width || r.mask.height != height)
      throw InputError(path, field + ".segmentation.size",
                       "mask is " + std::to_string(r.mask.width) + "x" + std::to_string(r.mask.height) + ", the cloud " +
                           std::to_string(width) + "x" + std::to_string(height));
    if (r.category_id != 0 && !catalog.findId(r.category_id))
      throw InputError(path, field + ".category_id", "class " + std::to_string(r.category_id) + " is not in the catalog");
    if (r.score < min_score) continue;
    Instance inst;
    inst.class_id = r.category_id;
    inst.score = r.score;
    inst.full = decodeRle(r.mask);
    if (!r.visible.counts.empty()) inst.visible = decodeRle(r.visible);
    inst.box = boundingBox(inst.full);
    out.push_back(std::move(inst));
  }
  return out;
}

// Masks from a folder of PNGs, one instance each, in name order; "NAME_CLASS.png" names
// the class when CLASS is a catalog class.
Instances instancesFromFolder(const fs::path& dir, int width, int height, const Catalog& catalog) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(dir.string(), "", "no mask PNGs in the folder");
  Instances out;
  for (const auto& f : files) {
    const Image<std::uint8_t> png = readPng(f.string());
    if (png.width != width || png.height != height)
      throw InputError(f.string(), "size",
                       "mask is " + std::to_string(png.width) + "x" + std::to_string(png.height) + ", the cloud " +
                           std::to_string(width) + "x" + std::to_string(height));
    Instance inst;
    inst.full = Mask(width, height, 1, 0);
    for (std::size_t p = 0; p < inst.full.pixels(); ++p) inst.full.data[p] = png.data[p * png.channels] > 127;
    const std::string stem = f.stem().string();
    const auto underscore = stem.find('_');
    if (underscore != std::string::npos)
      for (std::size_t at = underscore; at != std::string::npos; at = stem.find('_', at + 1))
        if (const ObjectClass* c = catalog.find(stem.substr(at + 1))) {
          inst.class_id = c->id;
          break;
        }
    inst.box = boundingBox(inst.full);
    out.push_back(std::move(inst));
  }
  return out;
}

// The bin's interior and the space above it, as a world-frame axis-aligned region.
Bounds3 binBounds(const Bin& bin) {
  Bounds3 b{Eigen::Vector3d::Constant(INFINITY), Eigen::Vector3d::Constant(-INFINITY)};
  const double hx = bin.inner_size.x() / 2, hy = bin.inner_size.y() / 2, top = bin.wall_height + 0.10;
  for (const double x : {-hx, hx})
    for (const double y : {-hy, hy})
      for (const double z : {-0.01, top}) {  // a little below the floor: floor points sit on a voxel boundary
        const Eigen::Vector3d p = bin.pose * Eigen::Vector3d(x, y, z);
        b.min = b.min.cwiseMin(p);
        b.max = b.max.cwiseMax(p);
      }
  return b;
}

// The bin's interior up to 10 cm over its walls, `inset` metres in from each wall.
OrientedBox binInterior(const Bin& bin, double inset) {
  OrientedBox inside;
  inside.center = bin.pose * Eigen::Vector3d(0, 0, bin.wall_height / 2 + 0.05);
  inside.rotation = Eigen::Quaterniond(bin.pose.linear());
  inside.size = {bin.inner_size.x() - 2 * inset, bin.inner_size.y() - 2 * inset, bin.wall_height + 0.1};
  return inside;
}

// For recorded clouds: around the segments' points, or the bulk of the cloud when none.
Bounds3 recordedBounds(const Perception& p) {
  std::vector<Eigen::Vector3f> pts;
  for (const auto& s : p.fusion.segments) pts.insert(pts.end(), s.points.begin(), s.points.end());
  double margin = 0.05;
  if (pts.empty()) {
    margin = 0;
    for (std::size_t i = 0; i < p.cloud.pixels(); i += 7) {
      const Eigen::Vector3f c(p.cloud.data[3 * i], p.cloud.data[3 * i + 1], p.cloud.data[3 * i + 2]);
      if (c.allFinite()) pts.push_back((p.camera.pose * c.cast<double>()).cast<float>());
    }
  }
  if (pts.empty()) return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Bounds3 b;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<float> v;
    v.reserve(pts.size());
    for (const auto& q : pts) v.push_back(q[axis]);
    std::sort(v.begin(), v.end());
    // The 1st and 99th percentiles: a few stray points must not blow the region up.
    b.min[axis] = v[v.size() / 100] - margin;
    b.max[axis] = v[v.size() - 1 - v.size() / 100] + margin;
  }
  b.max.z() += 0.10;  // the space above the objects, where a gripper comes from
  return b;
}

// The pass `plain` was decoded from, decoded once more inside the strongest target's box,
// every class down to `on_target_score`: of the fainter detections, those lying on the
// target join, and the evidence says which.
void lookOnTarget(Perception& p, const PerceiveJob& job, const Catalog& catalog, NetSegmenter& net, const NetForward& seen,
                  const Instances& plain) {
  const Instance* target = nullptr;
  for (const Instance& i : p.instances)
    if (i.class_id == job.wanted_class && (!target || i.score > target->score)) target = &i;
  if (!target) return;
  // `plain` may be p.instances itself: both are read before anything joins them.
  Instances on = faintOnTarget(p.instances, *target, net.fainter(seen, plain, job.on_target_score, target->box),
                               job.score_threshold, kOnTargetInside, NetDecode{}.mask_nms_iou);
  if (on.empty()) return;
  char one[96];
  std::snprintf(one, sizeof one, "looked on the target down to score %.2f, found", job.on_target_score);
  std::string line = one;
  for (const Instance& i : on) {
    const ObjectClass* c = catalog.findId(i.class_id);
    std::snprintf(one, sizeof one, "%s %s at %.2f", &i == &on.front() ? "" : ",", c ? c->name.c_str() : "unknown", i.score);
    line += one;
  }
  p.second_look += (p.second_look.empty() ? "" : "; ") + line;
  for (Instance& i : on) p.instances.push_back(std::move(i));
}

}  // namespace

Perception perceive(const PerceiveJob& job, const Catalog& catalog) {
  Perception p;
  std::string segmenter = job.segmenter;
  if (segmenter.empty()) segmenter = !job.scene.empty() ? "oracle" : !job.masks.empty() ? "file" : "cluster";
  if (segmenter != "oracle" && segmenter != "file" && segmenter != "cluster" && !runsTheNet(segmenter)) {
    std::string names = "oracle, net, file, cluster";
    for (const auto& n : truthAblationNames()) names += ", " + n;
    throw InputError("--segmenter", "", "unknown segmenter '" + segmenter + "' (" + names + ")");
  }
  p.segmenter = segmenter;
  const RecordedInput& r = job.recorded;
  const bool recorded = !r.cloud.empty() || !r.depth.empty() || !r.bop.empty();
  if (job.scene.empty() == !recorded)
    throw InputError("perceive", "", "give a scene, or one of --cloud, --depth and --bop: not both, not neither");

  if (!job.scene.empty()) {
    p.source = job.scene;
    const Scene scene = loadScene(job.scene, catalog);
    p.frame = renderScene(scene, catalog);
    p.camera = p.frame->camera;
    p.cloud = p.frame->cloud;
    p.rgb = p.frame->rgb;
    p.bin = scene.bin;
  } else {
    RecordedFrame f = readRecordedFrame(r);
    p.source = f.source;
    p.camera = f.camera;
    p.cloud = std::move(f.cloud);
    p.rgb = std::move(f.rgb);
    p.support = f.support;
    p.input_note = f.note;
  }

  segmentAndFuse(p, job, catalog);
  return p;
}

std::unique_ptr<NetSegmenter> perceptionNet(const PerceiveJob& job) {
  NetDecode decode;
  decode.score_threshold = job.score_threshold;
  decode.mask_threshold = job.mask_threshold;
  decode.seen_threshold = job.seen_threshold;
  decode.wanted_score = job.wanted_score;
  decode.wanted_first_below = job.second_look_below;
  return std::make_unique<NetSegmenter>(job.model, decode);
}

void segmentAndFuse(Perception& p, const PerceiveJob& job, const Catalog& catalog, NetSegmenter* net_in) {
  const std::string& segmenter = p.segmenter;
  const std::optional<TruthAblation> ablation = truthAblationOf(segmenter);
  const bool learned = runsTheNet(segmenter);
  const int W = p.cloud.width, H = p.cloud.height;
  if (segmenter == "oracle") {
    if (!p.frame) throw InputError("--segmenter", "", "the oracle needs a scene: recorded data has no ground truth");
    // Full masks only: who owns each overlap is fusion's to find out, as with any segmenter.
    for (std::size_t i = 0; i < p.frame->objects.size(); ++i) {
      if (countPixels(p.frame->visibleMask(i)) == 0) continue;
      Instance inst;
      inst.class_id = p.frame->objects[i].class_id;
      inst.full = p.frame->objects[i].full;
      inst.box = boundingBox(inst.full);
      p.instances.push_back(std::move(inst));
      p.frame_object.push_back(static_cast<int>(i));
    }
  } else if (segmenter == "file") {
    if (job.masks.empty()) throw InputError("--masks", "", "the file segmenter needs --masks");
    if (!fs::exists(job.masks)) throw InputError(job.masks, "", "does not exist");
    p.instances = fs::is_directory(job.masks) ? instancesFromFolder(job.masks, W, H, catalog)
                                              : instancesFromResults(job.masks, W, H, catalog, job.score_threshold);
  } else if (learned) {
    std::unique_ptr<NetSegmenter> own;
    if (!net_in) own = perceptionNet(job);
    NetSegmenter& net = net_in ? *net_in : *own;
    // Only the net looks for a class: the folder names it only then.
    if (const ObjectClass* c = job.wanted_class > 0 ? catalog.findId(job.wanted_class) : nullptr) p.wanted = c->name;
    const Image<float> depth = depthOfCloud(p.cloud);
    SegmentInput in;
    in.rgb = p.rgb.empty() ? nullptr : &p.rgb;
    in.depth = &depth;
    if (!in.rgb && net.shape().input != NetInput::Depth)
      throw InputError("--rgb", "", "the net's model reads colour and " + p.source + " has none: give the colour image");
    const std::shared_ptr<const NetForward> seen = net.forward(in);
    p.instances = net.decode(*seen, 0);
    std::optional<Instances> plain;  // the plain decoding, set aside only when the second look replaces it
    const auto wanted = [&](const Instance& i) { return i.class_id == job.wanted_class; };
    const auto surely_wanted = [&](const Instance& i) { return wanted(i) && i.score >= job.second_look_below; };
    if (job.wanted_class > 0 && std::none_of(p.instances.begin(), p.instances.end(), surely_wanted)) {
      // The same pass decoded again: what scored above the threshold comes back as before;
      // only the wanted class's fainter detections join it.
      Instances again = net.decode(*seen, job.wanted_class);
      const auto found = std::find_if(again.begin(), again.end(), wanted);
      const ObjectClass* c = catalog.findId(job.wanted_class);
      const std::string what = c ? c->name : "class " + std::to_string(job.wanted_class);
      const float sure = std::max(job.score_threshold, job.second_look_below);
      char line[200];
      if (found == again.end())
        std::snprintf(line, sizeof line, "no %s detected at score >= %.2f, nor when looked for alone down to %.2f",
                      what.c_str(), sure, job.wanted_score);
      else
        std::snprintf(line, sizeof line, "no %s detected at score >= %.2f; looked for alone, one shows at %.2f", what.c_str(),
                      sure, found->score);
      p.second_look = line;
      if (found != again.end()) plain = std::exchange(p.instances, std::move(again));
    }
    if (job.wanted_class > 0 && job.on_target_score < job.score_threshold)
      lookOnTarget(p, job, catalog, net, *seen, plain ? *plain : p.instances);
    if (ablation) applyTruth(p, *ablation);
  } else {
    ClusterConfig cfg;
    if (p.bin) cfg.region = binInterior(*p.bin, 0.005);  // clear of the walls, so they do not join the objects
    p.instances = clusterInstances(p.cloud, p.camera, cfg);
  }

  std::map<int, std::string> names;
  FusionConfig fcfg;
  for (const auto& c : catalog.classes()) names[c.id] = c.name;
  fcfg.segments.class_size = catalog.sizes();
  if (p.bin) {
    fcfg.segments.support_height = p.bin->pose.translation().z();
    fcfg.objects_region = binInterior(*p.bin, 0.003);  // a mask's reach takes no wall
  }
  fcfg.mask_reach_px = learned ? job.mask_reach : 0;
  fcfg.occlusion.mask_margin_px = job.mask_margin >= 0 ? job.mask_margin : learned ? kPredictedMaskMargin : 0;
  try {
    p.fusion = fuse(p.cloud, p.camera, p.instances, names, fcfg);
  } catch (const std::invalid_argument& e) {
    throw InputError(job.masks.empty() ? p.source : job.masks, "", e.what());
  }
  p.bounds = p.bin ? binBounds(*p.bin) : recordedBounds(p);
}

std::vector<int> frameObjectsOf(const Perception& p) {
  if (!p.frame_object.empty()) return p.frame_object;
  if (!p.frame) return {};
  std::vector<const Mask*> truth;
  for (const auto& o : p.frame->objects) truth.push_back(&o.full);
  return matchByIou(p.instances, truth);
}

OccupancyMap occupancyOf(const Perception& p, double resolution) {
  OccupancyConfig cfg;
  cfg.resolution = resolution;
  // Keep the region within a few million voxels: a recorded room is not a bin.
  const Eigen::Vector3d extent = p.bounds.max - p.bounds.min;
  while (extent.x() * extent.y() * extent.z() / std::pow(cfg.resolution, 3) > 8e6) cfg.resolution *= 2;
  return OccupancyMap::fromDepth(p.fusion.depth, p.camera, visibleOwners(p.fusion.segments, p.camera), p.bounds, cfg);
}

Image<std::uint16_t> visibleOwners(const Segments& segments, const CameraModel& camera) {
  Image<std::uint16_t> owners(camera.width, camera.height, 1, 0);
  for (std::size_t i = 0; i < segments.size(); ++i)
    for (std::size_t p = 0; p < owners.pixels() && p < segments[i].visible.data.size(); ++p)
      if (segments[i].visible.data[p]) owners.data[p] = static_cast<std::uint16_t>(i + 1);
  return owners;
}

int runPerceiveJob(const PerceiveJob& job) { return runPerceiveJob(job, Catalog::load(job.catalog)); }

int runPerceiveJob(const PerceiveJob& job, const Catalog& catalog) {
  const Perception p = perceive(job, catalog);
  const OccupancyMap occupancy = occupancyOf(p, job.resolution);
  writePerception(p, occupancy, job.out);
  return static_cast<int>(p.fusion.segments.size());
}

}  // namespace pilepick
