#include "pilepick/pipeline/dataset_job.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "pilepick/config/dataset_config.h"
#include "pilepick/core/atomic_file.h"
#include "pilepick/core/file_names.h"
#include "pilepick/core/error.h"
#include "pilepick/core/parallel.h"
#include "pilepick/core/progress.h"
#include "pilepick/core/read_file.h"
#include "pilepick/core/random.h"
#include "pilepick/dataset/bop_writer.h"
#include "pilepick/physics/arrangements.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/sensor/depth_camera.h"
#include "scene_folders.h"

namespace pilepick {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Everything that decides the dataset's bytes; a folder holds one dataset only.
std::string infoJson(const DatasetConfig& c) {
  const CameraModel& k = c.camera;
  const DepthNoise& n = k.noise;
  const nlohmann::json j = {
      {"generator", "pilepick dataset generate"},
      {"format", "BOP + COCO-amodal"},
      {"config",
       {{"name", c.name}, {"split", c.split}, {"piles", c.piles}, {"views_per_pile", c.views_per_pile},
        {"objects", c.objects}, {"classes", c.classes}, {"seed", c.seed},
        {"camera", {{"width", k.width}, {"height", k.height}, {"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy},
                    {"near", k.near}, {"far", k.far}, {"distance", c.camera_distance},
                    {"max_tilt_deg", c.max_tilt_deg}, {"target_jitter", c.target_jitter}}},
        {"noise", {{"enabled", n.enabled}, {"axial_a", n.axial_a}, {"axial_b", n.axial_b}, {"axial_z0", n.axial_z0},
                   {"lateral_px", n.lateral_px}, {"edge_threshold", n.edge_threshold}, {"edge_dropout", n.edge_dropout}}},
        {"lighting_jitter", c.lighting_jitter}, {"colour_jitter", c.colour_jitter},
        {"min_visible_fraction", c.min_visible_fraction}}}};
  return j.dump(2) + "\n";
}

// The camera of view `v`: the nominal top-down view at `distance`, tilted up to
// max_tilt in a random direction, aimed near the bin's centre, turned about its axis.
CameraModel viewCamera(const DatasetConfig& c, const Bin& bin, Rng& rng) {
  const CameraTilt t = randomTilt(c.max_tilt_deg, rng);
  const double roll = rng.uniform(0, 2 * M_PI);
  const Eigen::Vector3d target(rng.uniform(-1, 1) * c.target_jitter, rng.uniform(-1, 1) * c.target_jitter, 0);
  return tiltedCamera(c.camera, bin, c.camera_distance, t, target,
                      Eigen::Vector3d(std::cos(roll), std::sin(roll), 0));
}

struct Stage {
  std::atomic<long long> physics{0}, render{0}, write{0};
  static long long ns(Clock::time_point since) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - since).count();
  }
};

// Makes scene `index` into `folder`: pile, views, files; its COCO fragment.
std::string makeScene(const DatasetConfig& c, const Catalog& catalog, const fs::path& folder, const std::string& rel, int index,
                      Stage& stage) {
  const std::uint64_t seed = seedFor(c.seed, static_cast<std::uint64_t>(index));
  auto t = Clock::now();
  const Bin bin;
  const DropReport pile = dropArrangedPile(bin, catalog, drawClasses(c.classes, c.objects, seed), c.arrangements, seed);
  Scene scene;
  scene.bin = bin;
  scene.objects = pile.objects;
  Rng rng(seedFor(seed, 3));
  for (SceneObject& o : scene.objects) {
    Eigen::Vector3f colour = catalog.find(o.class_name)->appearance.colour;
    for (int k = 0; k < 3; ++k) colour[k] = std::clamp(colour[k] * static_cast<float>(1 + rng.uniform(-1, 1) * c.colour_jitter), 0.f, 1.f);
    o.colour = colour;
  }
  stage.physics += Stage::ns(t);

  t = Clock::now();
  std::vector<AnnotatedView> views;
  for (int v = 0; v < c.views_per_pile; ++v) {
    scene.camera = viewCamera(c, bin, rng);
    scene.camera.noise.seed = static_cast<unsigned>(seedFor(seed, 100 + v));
    if (scene.camera.noise.enabled) {
      // A generator of its own: a preset's other draws stay what they were without the mix.
      Rng mix(seedFor(seed, 200 + v));
      DepthNoise& n = scene.camera.noise;
      n.enabled = mix.uniform() < c.noise_share;
      const auto jittered = [&](double value) { return value * (1 + mix.uniform(-1, 1) * c.noise_jitter); };
      n.axial_a = jittered(n.axial_a);
      n.axial_b = jittered(n.axial_b);
      n.lateral_px = jittered(n.lateral_px);
    }
    RenderOptions options;
    options.threads = 1;  // scenes run in parallel already
    options.lighting.ambient *= static_cast<float>(1 + rng.uniform(-1, 1) * c.lighting_jitter);
    options.lighting.diffuse *= static_cast<float>(1 + rng.uniform(-1, 1) * c.lighting_jitter);
    options.lighting.direction += Eigen::Vector3f(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), 0);
    AnnotatedView view;
    view.frame = renderScene(scene, catalog, options);
    view.objects = annotate(view.frame, scene.objects, c.min_visible_fraction);
    views.push_back(std::move(view));
  }
  stage.render += Stage::ns(t);

  t = Clock::now();
  std::string fragment = writeBopScene(folder, rel, index, views, static_cast<long>(index) * c.views_per_pile);
  stage.write += Stage::ns(t);
  return fragment;
}

}  // namespace

GenerateReport generateDataset(const GenerateOptions& o) {
  const auto start = Clock::now();
  const Catalog catalog = Catalog::load(o.catalog_path);
  DatasetConfig c = loadDatasetConfig(o.config_path, catalog.classNames());
  if (o.min_visible_fraction) {
    if (*o.min_visible_fraction < 0 || *o.min_visible_fraction > 1)
      throw InputError("--min-visible-fraction", "", "must lie in [0, 1]");
    c.min_visible_fraction = *o.min_visible_fraction;
  }
  SceneFolderJob job;
  job.root = o.out;
  job.split = c.split;
  job.info = infoJson(c);
  job.scenes = c.piles;
  job.shard_index = o.shard_index;
  job.shard_count = o.shard_count;
  job.resume = o.resume;
  job.threads = o.threads;
  job.quiet = o.quiet;
  Stage stage;
  const SceneFolderRun run = runSceneFolders(
      job, [&](int i, const fs::path& folder, const std::string& rel) { return makeScene(c, catalog, folder, rel, i, stage); },
      [&](const std::vector<std::string>& fragments) {
        writeBopModels(job.root, c.camera, catalog, c.classes);
        writeFileAtomically(job.root / ("coco_" + c.split + ".json"), mergeCocoAmodal(fragments, catalog, c.classes, c.name));
      });
  GenerateReport report;
  report.scenes = c.piles;
  report.made = run.made;
  report.kept = run.kept;
  report.missing = run.missing;
  report.merged = run.merged;
  report.physics_seconds = stage.physics / 1e9;
  report.render_seconds = stage.render / 1e9;
  report.write_seconds = stage.write / 1e9;
  report.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace pilepick
