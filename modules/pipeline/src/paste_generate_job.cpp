#include "pilepick/pipeline/paste_generate_job.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"
#include "pilepick/core/random.h"
#include "pilepick/core/read_file.h"
#include "pilepick/dataset/bop_writer.h"
#include "pilepick/paste/photo.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/viz/png.h"
#include "scene_folders.h"

namespace pilepick {
namespace {

namespace fs = std::filesystem;

std::set<std::string> rejectedNames(const fs::path& file) {
  std::set<std::string> names;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find('#'));
    const auto b = line.find_first_not_of(" \t\r"), e = line.find_last_not_of(" \t\r");
    if (b != std::string::npos) names.insert(line.substr(b, e - b + 1));
  }
  return names;
}

// The catalog class's smallest extent: how high it stands lying on its broadest side.
double restingHeight(const ObjectClass& c) {
  Eigen::AlignedBox3f box;
  for (const auto& v : c.mesh.vertices) box.extend(v);
  return box.isEmpty() ? 0.04 : static_cast<double>(box.sizes().minCoeff());
}

std::vector<CutOut> loadCutOuts(const fs::path& dir, const Catalog& catalog, PasteGenerateReport& report) {
  const fs::path index = dir / "objects.json";
  if (!fs::is_regular_file(index)) throw InputError(index.string(), "", "missing: not a folder paste extract wrote");
  const std::set<std::string> rejected = rejectedNames(dir / "rejected.txt");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readWholeFile(index.string()));
  } catch (const nlohmann::json::exception&) {
    throw InputError(index.string(), "", "not valid JSON");
  }
  if (!j.is_object() || !j.contains("objects") || !j["objects"].is_array()) throw InputError(index.string(), "objects", "missing or not a list");
  std::vector<CutOut> cutouts;
  for (std::size_t i = 0; i < j["objects"].size(); ++i) {
    const nlohmann::json& o = j["objects"][i];
    const std::string field = "objects[" + std::to_string(i) + "]";
    if (!o.is_object() || !o.contains("name") || !o["name"].is_string() || !o.contains("class") || !o["class"].is_string())
      throw InputError(index.string(), field, "needs a name and a class");
    if (rejected.count(o["name"].get<std::string>())) {
      ++report.rejected;
      continue;
    }
    if (!o.contains("cutout") || !o["cutout"].is_string() || !o.contains("mask") || !o["mask"].is_string()) continue;  // no mask found
    const ObjectClass* cls = catalog.find(o["class"].get<std::string>());
    if (!cls) throw InputError(index.string(), field + ".class", "'" + o["class"].get<std::string>() + "' is not a class of the catalog");
    CutOut c;
    c.class_name = cls->name;
    c.class_id = cls->id;
    c.source = o["name"].get<std::string>();
    c.rgb = readPhoto((dir / o["cutout"].get<std::string>()).string());
    const Image<std::uint8_t> mask = readPng((dir / o["mask"].get<std::string>()).string());
    if (mask.width != c.rgb.width || mask.height != c.rgb.height || mask.channels != 1)
      throw InputError((dir / o["mask"].get<std::string>()).string(), "", "is not a grey mask of its cut-out's size");
    c.mask = Mask(mask.width, mask.height, 1, 0);
    for (std::size_t p = 0; p < mask.data.size(); ++p) c.mask.data[p] = mask.data[p] > 127;
    if (countPixels(c.mask) == 0) throw InputError((dir / o["mask"].get<std::string>()).string(), "", "is empty");
    c.height = restingHeight(*cls);
    cutouts.push_back(std::move(c));
  }
  if (cutouts.empty()) throw InputError(index.string(), "", "no cut-out left to paste (all rejected or without a mask)");
  report.cutouts = static_cast<int>(cutouts.size());
  return cutouts;
}

std::vector<std::pair<std::string, Image<std::uint8_t>>> loadBackgrounds(const fs::path& dir, const PasteSettings& s) {
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "", "is not a folder of background photos");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && isPhotoFile(e.path().string())) files.push_back(e.path());
  if (files.empty()) throw InputError(dir.string(), "", "holds no background photos (.png, .jpg, .jpeg)");
  std::sort(files.begin(), files.end());
  std::vector<std::pair<std::string, Image<std::uint8_t>>> backgrounds;
  for (const fs::path& f : files) {
    Image<std::uint8_t> im = readPhoto(f.string());
    if (im.width < s.width || im.height < s.height)
      throw InputError(f.string(), "", "is " + std::to_string(im.width) + " x " + std::to_string(im.height) +
                                           ", smaller than the images the objects are pasted into (" + std::to_string(s.width) +
                                           " x " + std::to_string(s.height) + ")");
    backgrounds.emplace_back(f.filename().string(), std::move(im));
  }
  return backgrounds;
}

// The camera the depth map is seen with: the reference camera's field of view, straight
// down from table_distance, at the images' size.
CameraModel pasteCamera(const PasteSettings& s) {
  CameraModel c = atImageSize(CameraModel{}, s.width, s.height);
  c.pose = lookAt(Eigen::Vector3d(0, 0, s.table_distance), Eigen::Vector3d::Zero());
  return c;
}

}  // namespace

PasteGenerateReport runPasteGenerate(const PasteGenerateJob& job, const Catalog& catalog) {
  const PasteSettings& s = job.settings;
  if (job.images < 1) throw InputError("--images", "", "must be at least 1");
  if (s.per_image < 1) throw InputError("--per-image", "", "must be at least 1");
  if (job.min_visible_fraction < 0 || job.min_visible_fraction > 1) throw InputError("--min-visible-fraction", "", "must lie in [0, 1]");
  PasteGenerateReport report;
  const std::vector<CutOut> cutouts = loadCutOuts(job.objects, catalog, report);
  const auto named_backgrounds = loadBackgrounds(job.backgrounds, s);
  std::vector<Image<std::uint8_t>> backgrounds;
  nlohmann::json background_names = nlohmann::json::array(), cutout_names = nlohmann::json::array();
  for (const auto& [name, im] : named_backgrounds) {
    background_names.push_back(name);
    backgrounds.push_back(im);
  }
  std::vector<std::string> classes;
  for (const CutOut& c : cutouts) {
    cutout_names.push_back(c.source);
    if (std::find(classes.begin(), classes.end(), c.class_name) == classes.end()) classes.push_back(c.class_name);
  }
  report.backgrounds = static_cast<int>(backgrounds.size());
  const CameraModel camera = pasteCamera(s);

  SceneFolderJob folders;
  folders.root = job.out;
  folders.split = job.split;
  folders.scenes = job.images;
  folders.shard_index = job.shard_index;
  folders.shard_count = job.shard_count;
  folders.resume = job.resume;
  folders.threads = job.threads;
  folders.quiet = job.quiet;
  folders.unit = "images";
  folders.info = nlohmann::json({{"generator", "pilepick paste generate"},
                                 {"format", "BOP + COCO-amodal"},
                                 {"config",
                                  {{"split", job.split}, {"images", job.images}, {"per_image", s.per_image}, {"seed", job.seed},
                                   {"width", s.width}, {"height", s.height}, {"min_size", s.min_size}, {"max_size", s.max_size},
                                   {"blend", toString(s.blend)}, {"colour_jitter", s.colour_jitter},
                                   {"table_distance", s.table_distance}, {"min_visible_fraction", job.min_visible_fraction},
                                   {"cutouts", cutout_names}, {"backgrounds", background_names}}}})
                     .dump(2) + "\n";
  std::atomic<long> pasted{0}, covered{0};
  const SceneFolderRun run = runSceneFolders(
      folders,
      [&](int i, const fs::path& folder, const std::string& rel) {
        Rng rng(seedFor(job.seed, static_cast<std::uint64_t>(i)));
        PastedImage p = composeImage(cutouts, backgrounds, s, rng);
        AnnotatedView view;
        view.frame.camera = camera;
        view.frame.rgb = std::move(p.rgb);
        view.frame.depth = std::move(p.depth);
        view.frame.visible = std::move(p.visible);
        std::vector<SceneObject> placed;
        for (PastedObject& o : p.objects) {
          // Where the paste lies on the table, turned as it was turned in the image.
          const double z = s.table_distance - o.top;
          const Eigen::Vector3d at_camera((o.u - camera.cx) * z / camera.fx, (o.v - camera.cy) * z / camera.fy, z);
          SceneObject placed_object;
          placed_object.class_name = o.class_name;
          placed_object.class_id = o.class_id;
          placed_object.pose = camera.pose * Eigen::Translation3d(at_camera) *
                               Eigen::AngleAxisd(-o.angle_deg * M_PI / 180, Eigen::Vector3d::UnitZ());
          placed.push_back(placed_object);
          view.frame.objects.push_back({o.class_name, o.class_id, std::move(o.full)});
        }
        view.objects = annotate(view.frame, placed, job.min_visible_fraction);
        long hidden = 0;
        for (const ObjectAnnotation& a : view.objects) hidden += a.px_count_all > 0 && a.px_count_visib == 0;
        pasted += static_cast<long>(view.objects.size());
        covered += hidden;
        return writeBopScene(folder, rel, i, {view}, i);
      },
      [&](const std::vector<std::string>& fragments) {
        writeBopCamera(job.out, camera);
        writeFileAtomically(fs::path(job.out) / ("coco_" + job.split + ".json"),
                            mergeCocoAmodal(fragments, catalog, classes, "pilepick paste generate"));
      });
  report.images = job.images;
  report.made = run.made;
  report.kept = run.kept;
  report.missing = run.missing;
  report.merged = run.merged;
  report.pasted = pasted;
  report.covered = covered;
  return report;
}

}  // namespace pilepick
