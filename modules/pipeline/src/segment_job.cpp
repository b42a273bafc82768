#include "pilepick/pipeline/segment_job.h"

#include <cstdio>
#include <filesystem>
#include <map>

#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"
#include "pilepick/core/progress.h"
#include "pilepick/dataset/bop_reader.h"
#include "pilepick/dataset/coco_amodal_reader.h"
#include "pilepick/dataset/coco_results.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/segment/net_segmenter.h"
#include "pilepick/sensor/depth_camera.h"
#include "pilepick/viz/overlay.h"
#include "pilepick/viz/png.h"

namespace pilepick {
namespace {

namespace fs = std::filesystem;

struct InputImage {
  long id = 0;
  Image<std::uint8_t> rgb;
  Image<float> depth;
};

// The COCO-amodal file of a dataset folder: its one coco_*.json; empty when it has none.
std::string cocoFileIn(const fs::path& dir) {
  std::vector<fs::path> found;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("coco_", 0) == 0 && e.path().extension() == ".json") found.push_back(e.path());
  }
  if (found.size() > 1) throw InputError(dir.string(), "", "more than one coco_*.json: name the one to use");
  return found.empty() ? std::string() : found[0].string();
}

// A dataset's ground truth and the folder its file names are relative to: a COCO-amodal
// file, a folder holding one, or a BOP split folder without one (a real BOP dataset's).
std::vector<GtImage> groundTruthOf(const fs::path& path, std::string& root) {
  if (fs::is_directory(path)) {
    const std::string coco = cocoFileIn(path);
    if (!coco.empty()) {
      root = path.string();
      return readCocoAmodal(coco);
    }
    if (isBopSplit(path.string())) {
      root = path.string();
      return readBopSplit(path.string());
    }
    throw InputError(path.string(), "", "no COCO-amodal file (coco_*.json) in the folder, and no BOP scene folders");
  }
  root = path.parent_path().string();
  return readCocoAmodal(path.string());
}

}  // namespace

int runSegmentJob(const SegmentJob& job) {
  const Catalog catalog = Catalog::load(job.catalog);
  NetDecode decode;
  decode.score_threshold = job.score_threshold;
  decode.views = job.views;
  NetSegmenter net(job.model, decode);

  // Gather the images lazily: a dataset can hold more than memory likes.
  std::vector<GtImage> dataset;
  std::string root;
  InputImage single;
  const fs::path in = job.input;
  const std::string ext = in.extension().string();
  if (fs::is_directory(in) || ext == ".json") {
    dataset = groundTruthOf(in, root);
  } else if (ext == ".yaml" || ext == ".yml") {
    const Frame f = renderScene(loadScene(in.string(), catalog), catalog);
    single.rgb = f.rgb;
    single.depth = f.depth;
  } else if (ext == ".png") {
    single.rgb = readPng(in.string());
    if (single.rgb.channels != 3) throw InputError(in.string(), "", "expected an RGB image");
  } else {
    throw InputError(in.string(), "", "unknown input (expected .png, .yaml, a COCO-amodal .json or a dataset folder)");
  }
  const int count = dataset.empty() ? 1 : static_cast<int>(dataset.size());
  std::map<int, std::string> names;
  for (const auto& c : catalog.classes()) names[c.id] = c.name;
  std::vector<PredictionRecord> records;
  Progress progress("images", count, count < 10);
  for (int i = 0; i < count; ++i) {
    InputImage image;
    if (dataset.empty()) {
      image = single;
    } else {
      image.id = dataset[i].id;
      image.rgb = loadRgb(dataset[i], root);
      image.depth = loadDepth(dataset[i], root);
    }
    SegmentInput si{&image.rgb, image.depth.empty() ? nullptr : &image.depth, image.id};
    Instances found;
    try {
      found = net.segment(si);
    } catch (const std::invalid_argument& e) {
      throw InputError(job.input, "", e.what());
    }
    std::vector<OverlayInstance> drawn;
    for (const Instance& inst : found) {
      records.push_back({image.id, inst.class_id, inst.score, encodeRle(inst.full), inst.visible.empty() ? Rle{} : encodeRle(inst.visible)});
      char label[96];
      std::snprintf(label, sizeof label, "%s %.2f", names.count(inst.class_id) ? names[inst.class_id].c_str() : "?", inst.score);
      drawn.push_back({inst.full, Mask(), label});
    }
    if (job.overlays)
      writeFileAtomically(fs::path(job.out) / "overlays" / (std::to_string(image.id) + ".png"),
                          encodePng(drawOverlay(image.rgb, drawn)));
    progress.tick();
  }
  if (count >= 10) progress.finish();
  writeFileAtomically(fs::path(job.out) / "predictions.json", encodeCocoResults(records));
  return count;
}

SegmentationReport evaluateFiles(const std::string& predictions, const std::string& ground_truth,
                                 const std::string& annotation, double min_score) {
  std::string root;
  const std::vector<GtImage> gt = groundTruthOf(ground_truth, root);
  const std::vector<PredictionRecord> pred = readCocoResults(predictions);
  std::map<long, const GtImage*> by_id;
  std::vector<EvalTruth> truths;
  for (const GtImage& im : gt) {
    by_id[im.id] = &im;
    for (const GtObject& o : im.objects) {
      EvalTruth t;
      t.image_id = im.id;
      t.class_id = o.class_id;
      t.mask = annotation == "visible" ? o.visible : o.full;
      const std::uint64_t full = rleArea(o.full);
      t.visible_fraction = full ? static_cast<double>(rleArea(o.visible)) / full : 0;
      t.ignore = o.ignore;
      if (annotation == "visible" && rleArea(t.mask) == 0) continue;  // nothing to see, nothing to find
      truths.push_back(std::move(t));
    }
  }
  std::vector<EvalPrediction> preds;
  for (std::size_t i = 0; i < pred.size(); ++i) {
    const auto it = by_id.find(pred[i].image_id);
    const std::string field = "[" + std::to_string(i) + "]";
    if (it == by_id.end())
      throw InputError(predictions, field + ".image_id", std::to_string(pred[i].image_id) + " is not an image of " + ground_truth);
    if (pred[i].mask.width != it->second->width || pred[i].mask.height != it->second->height)
      throw InputError(predictions, field + ".segmentation.size",
                       "mask is " + std::to_string(pred[i].mask.height) + "x" + std::to_string(pred[i].mask.width) +
                           ", the image " + std::to_string(it->second->height) + "x" + std::to_string(it->second->width));
    // Scored against the visible truth, a prediction's own visible mask stands for it when it has one.
    const bool own_visible = annotation == "visible" && !pred[i].visible.counts.empty();
    preds.push_back({pred[i].image_id, pred[i].category_id, pred[i].score, own_visible ? pred[i].visible : pred[i].mask});
  }
  return evaluateSegmentation(truths, preds, min_score);
}

}  // namespace pilepick
