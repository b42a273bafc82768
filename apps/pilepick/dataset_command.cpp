// pilepick dataset generate --config C --out DIR | pilepick dataset stats DIR|COCO.json
#include <filesystem>
#include <iostream>
#include <memory>
#include <tuple>

#include "commands.h"
#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"
#include "pilepick/dataset/dataset_stats.h"
#include "pilepick/pipeline/dataset_job.h"
#include "pilepick/scene/catalog.h"

namespace pilepick::cli {
namespace {

void addGenerate(CLI::App& dataset) {
  struct Args {
    GenerateOptions o;
    std::string shard;
    double min_visible = -1;
  };
  auto args = std::make_shared<Args>();
  args->o.catalog_path = defaultCatalog();
  CLI::App* cmd = dataset.add_subcommand("generate", "Generate a BOP + COCO-amodal dataset of simulated piles");
  cmd->add_option("--config", args->o.config_path, "Dataset preset (configs/datagen/*.yaml)")->required();
  cmd->add_option("--out", args->o.out, "Output folder")->required();
  cmd->add_option("--catalog", args->o.catalog_path, "Object catalog (YAML)")->capture_default_str();
  cmd->add_option("--threads", args->o.threads, "Scenes made in parallel (0: all cores)");
  cmd->add_option("--shard", args->shard, "K/N: make only scenes i with i mod N = K");
  cmd->add_flag("--resume", args->o.resume, "Continue an interrupted run, keeping complete scenes");
  cmd->add_option("--min-visible-fraction", args->min_visible,
                  "Flag annotations whose visible area is below this share of the image as ignore");
  cmd->add_flag("--quiet", args->o.quiet, "No progress line");
  cmd->callback([args] {
    GenerateOptions o = args->o;
    if (!args->shard.empty()) std::tie(o.shard_index, o.shard_count) = shardArgument(args->shard);
    if (args->min_visible >= 0) o.min_visible_fraction = args->min_visible;
    const GenerateReport r = generateDataset(o);
    const double per = r.made ? 1.0 / r.made : 0;
    std::cout << "made " << r.made << " scenes, kept " << r.kept << ", " << r.missing << " left for other shards; "
              << (r.merged ? "merged COCO-amodal annotations" : "not merged yet") << "\n";
    if (r.made)
      std::cout << "per scene (one thread): physics " << r.physics_seconds * per * 1000 << " ms, render "
                << r.render_seconds * per * 1000 << " ms, write " << r.write_seconds * per * 1000 << " ms; "
                << r.made / r.wall_seconds << " scenes/s over " << r.wall_seconds << " s\n";
  });
}

void addStats(CLI::App& dataset) {
  struct Args {
    std::string input, out, catalog = defaultCatalog();
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = dataset.add_subcommand("stats", "The Dataset Statistical Tool: occlusion, classes, mask sizes");
  cmd->add_option("input", args->input, "BOP dataset folder, or a COCO-amodal JSON file")->required();
  cmd->add_option("--out", args->out, "Folder for stats.json and stats.html (default: beside the input)");
  cmd->add_option("--catalog", args->catalog, "Object catalog, for BOP class names")->capture_default_str();
  cmd->callback([args] {
    namespace fs = std::filesystem;
    std::uint64_t images = 0;
    std::vector<StatsObject> objects;
    const bool folder = fs::is_directory(args->input);
    if (folder)
      objects = readBopObjects(args->input, Catalog::load(args->catalog), &images);
    else
      objects = readCocoAmodalObjects(args->input, &images);
    const DatasetStats s = computeStats(objects, images);
    const fs::path out = !args->out.empty() ? fs::path(args->out)
                         : folder          ? fs::path(args->input)
                                           : fs::path(args->input).parent_path();
    writeFileAtomically(out / "stats.json", statsJson(s));
    writeFileAtomically(out / "stats.html", statsHtml(s, fs::path(args->input).filename().string()));
    std::cout << images << " images, " << s.objects << " objects: " << s.occluded << " occluded (" << s.hidden
              << " fully hidden), " << s.non_occluded << " non-occluded, " << s.bad_masks << " bad masks -> "
              << (out / "stats.html").string() << "\n";
  });
}

}  // namespace

void addDataset(CLI::App& app) {
  CLI::App* dataset = app.add_subcommand("dataset", "Generate datasets and measure them");
  dataset->require_subcommand(1);
  addGenerate(*dataset);
  addStats(*dataset);
}

}  // namespace pilepick::cli
