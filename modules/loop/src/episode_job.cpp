#include "pilepick/loop/episode_job.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"
#include "pilepick/core/resize.h"
#include "pilepick/loop/bench_job.h"
#include "pilepick/physics/pile_simulator.h"
#include "pilepick/pipeline/decide_job.h"
#include "pilepick/pipeline/plan_job.h"
#include "pilepick/pipeline/view_job.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/viz/png.h"
#include "pilepick/viz/view_page.h"
#include "pilepick/viz/view_sheet.h"

namespace pilepick {
namespace {

namespace fs = std::filesystem;

constexpr int kThumbWidth = 320, kThumbHeight = 240;

std::string stepFolder(int step) {
  char name[16];
  std::snprintf(name, sizeof name, "%02d", step);
  return name;
}

// The pile the episode starts from: the scene's objects, or a dropped pile, settled.
Scene startingPile(const EpisodeJob& job, const Catalog& catalog) {
  Scene scene;
  if (!job.scene.empty()) {
    scene = loadScene(job.scene, catalog);
  } else {
    scene.objects = dropPile(scene.bin, catalog, drawClasses(catalog.classNames(), job.objects, *job.seed), *job.seed).objects;
    scene.seed = static_cast<unsigned>(*job.seed);
    scene.camera = defaultCamera(scene.bin);
  }
  PileSimulator sim(scene.bin, catalog);
  for (const SceneObject& o : scene.objects) sim.add(o);
  sim.settle();
  scene.objects = sim.objects();
  return scene;
}

// One line per step for the contact sheet and the console.
std::string stepLine(const EpisodeStep& s) {
  std::string line = std::to_string(s.index) + ": " + s.action;
  if (s.segment >= 0) line += " " + s.segment_class;
  if (!s.planned && s.action != "none") line += ", no path";
  if (!s.removed.empty()) line += ", took out " + s.removed;
  else if (s.action == "grasp" && s.planned && !s.holds_on_true_shape) line += ", the grasp slipped";
  if (!s.disturbed.empty()) line += ", " + std::to_string(s.disturbed.size()) + " moved";
  return line;
}

}  // namespace

EpisodeRecord runEpisodeJob(const EpisodeJob& given) {
  EpisodeJob job = given;
  if (job.out.empty()) throw InputError("episode", "--out", "missing");
  const int sources = !job.scene.empty() + job.seed.has_value() + !job.bench.empty();
  if (sources != 1) throw InputError("episode", "scene", "give one of a scene file, --seed or --bench with --pile");
  if (!job.bench.empty() && job.pile < 0) throw InputError("episode", "--pile", "--bench needs the index of one of its piles");
  if (job.objects < 1 || job.objects > 40) throw InputError("episode", "--objects", "must be 1..40");
  const Catalog catalog = Catalog::load(job.settings.catalog);
  Scene start;
  std::uint64_t seed = 0;
  std::string source;
  if (!job.bench.empty()) {
    // A bench's pile replayed as the bench ran it: its target, seed and step limit.
    const BenchConfig cfg = loadBenchConfig(job.bench, catalog.classNames(), policyNames(), {"oracle", "net"});
    BenchPile pile = benchPile(cfg, catalog, job.pile);
    if (job.target.empty()) job.target = pile.target;
    job.settings.step_limit = cfg.step_limit;
    start = std::move(pile.scene);
    seed = pile.seed;
    source = job.bench + " pile " + std::to_string(job.pile);
  }
  if (job.target.empty()) throw InputError("episode", "--target", "missing");
  targetOf(catalog, job.target);  // an unknown class is refused before anything runs
  const EpisodeRunner runner(job.settings);
  if (job.bench.empty()) {
    start = startingPile(job, catalog);
    seed = start.seed;
    source = job.scene.empty() ? "--seed " + std::to_string(*job.seed) : job.scene;
  }
  const bool present = std::any_of(start.objects.begin(), start.objects.end(),
                                   [&](const SceneObject& o) { return o.class_name == job.target; });
  if (!present) throw InputError(source, "objects", "no " + job.target + " in the pile: nothing to fetch");

  const fs::path out = job.out;
  fs::create_directories(out / "steps");
  std::vector<Image<std::uint8_t>> thumbs;
  const EpisodeRecord record = runner.run(start, job.target, seed, [&](const EpisodeStep& s, const StepPictures& pictures) {
    const fs::path dir = out / "steps" / stepFolder(s.index);
    fs::create_directories(dir);
    const Image<std::uint8_t> picture = decisionPicture(pictures.view);
    writeFileAtomically(dir / "decision.png", encodePng(picture));
    writeFileAtomically(dir / "decision.json", encodeDecisionJson(pictures.view.decision, pictures.view.segments));
    thumbs.push_back(resizeRgb(picture, kThumbWidth, kThumbHeight));
    pictures.view.occupancy->writeOt(dir / "occupancy.ot");
    std::vector<std::string> inputs{(dir / "occupancy.ot").string()};
    if (pictures.path.action != ActionKind::None) {
      writeFileAtomically(dir / "plan.json", encodePlanJson(pictures.path, pictures.view, pictures.planner));
      inputs.push_back((dir / "plan.json").string());
    }
    ViewJob view;
    view.inputs = inputs;
    const ViewScene scene = loadViewScene(view);
    writeFileAtomically(dir / "view.png", encodePng(renderViewSheet(scene, view.views, 1280, 960)));
    writeFileAtomically(dir / "view.html", encodeViewPage(scene));
  });

  // The contact sheet: every step's decision, and what it did, under it.
  // Each picture carries its decision's headline already: the tiles get no caption.
  ViewScene sheet;
  sheet.notes.push_back("fetch " + job.target + ", policy " + record.policy + ", " + record.segmenter + " masks");
  for (const EpisodeStep& s : record.steps) sheet.notes.push_back(stepLine(s));
  sheet.notes.push_back(std::string(record.success ? "success" : "failure") + ": " + record.end + " after " +
                        std::to_string(record.actions) + " action(s)");
  const std::vector<std::string> names(thumbs.size());
  if (!thumbs.empty()) {
    const int columns = std::min<int>(4, static_cast<int>(thumbs.size()));
    const int rows = (static_cast<int>(thumbs.size()) + columns - 1) / columns;
    const int footer = static_cast<int>(sheet.notes.size()) * 18 + 12;
    SheetLayout layout;
    layout.columns = columns;
    layout.rows = rows;
    layout.tile_width = kThumbWidth;
    layout.tile_height = kThumbHeight;
    layout.footer_height = footer;
    writeFileAtomically(out / "contact.png", encodePng(composeSheet(layout, thumbs, names, sheet)));
  }
  writeFileAtomically(out / "times.json", encodeEpisodeTimes(record));
  writeFileAtomically(out / "episode.json", encodeEpisodeJson(record));  // last: the folder is whole
  return record;
}

}  // namespace pilepick
