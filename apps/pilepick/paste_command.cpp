// pilepick paste extract --photos DIR --out DIR [--config FILE]
// pilepick paste generate --objects DIR --backgrounds DIR --images N --per-image K --seed S --out DIR [...]
// pilepick paste photos --out DIR [--views N] [--background COLOUR] [--classes A,B] [--backgrounds N]
#include <iostream>
#include <memory>
#include <sstream>
#include <tuple>

#include "commands.h"
#include "pilepick/core/error.h"
#include "pilepick/pipeline/data_folder.h"
#include "pilepick/pipeline/paste_extract_job.h"
#include "pilepick/pipeline/paste_generate_job.h"
#include "pilepick/pipeline/paste_photos_job.h"
#include "pilepick/scene/catalog.h"

namespace pilepick::cli {
namespace {

// WxH as two whole numbers.
std::pair<int, int> sizeArgument(const std::string& option, const std::string& text) {
  const std::size_t x = text.find('x');
  try {
    std::size_t a = 0, b = 0;
    if (x == std::string::npos) throw std::invalid_argument(text);
    const int w = std::stoi(text.substr(0, x), &a), h = std::stoi(text.substr(x + 1), &b);
    if (a != x || b != text.size() - x - 1) throw std::invalid_argument(text);
    return {w, h};
  } catch (const std::exception&) {
    throw InputError(option, "", "expected WIDTHxHEIGHT, got '" + text + "'");
  }
}

void addExtract(CLI::App& paste) {
  auto job = std::make_shared<PasteExtractJob>();
  auto catalog = std::make_shared<std::string>(defaultCatalog());
  job->config = dataFile("configs/paste/extract.yaml");
  CLI::App* cmd = paste.add_subcommand("extract", "Cut the object out of every photo (Canny, largest contour, filled) for review");
  cmd->add_option("--photos", job->photos, "Folder of class folders of photos (PHOTOS/CLASS/*.png|jpg)")->required();
  cmd->add_option("--out", job->out, "Folder for the cut-outs, objects.json, review.png, review.html and rejected.txt")->required();
  cmd->add_option("--config", job->config, "Extraction settings (configs/paste/extract.yaml)")->capture_default_str();
  cmd->add_option("--catalog", *catalog, "Object catalog: class folders are named after its classes")->capture_default_str();
  cmd->callback([job, catalog] {
    const PasteExtractReport r = runPasteExtract(*job, Catalog::load(*catalog));
    std::cout << "extracted " << r.photos << " photos of " << r.classes << " classes; " << r.doubtful
              << " look doubtful and are listed in " << job->out << "/rejected.txt (review " << job->out << "/review.html)\n";
  });
}

void addGenerate(CLI::App& paste) {
  struct Args {
    PasteGenerateJob job;
    std::string catalog = defaultCatalog(), shard, size = "640x480", blend = "mixed";
    bool no_jitter = false;
  };
  auto args = std::make_shared<Args>();
  PasteGenerateJob& j = args->job;
  CLI::App* cmd = paste.add_subcommand("generate", "Full-shape dataset of cut-and-paste images (BOP + COCO-amodal)");
  cmd->add_option("--objects", j.objects, "Folder paste extract wrote")->required();
  cmd->add_option("--backgrounds", j.backgrounds, "Folder of background photos, each at least --size")->required();
  cmd->add_option("--images", j.images, "Images to make")->required();
  cmd->add_option("--per-image", j.settings.per_image, "Objects pasted into each image")->required();
  cmd->add_option("--seed", j.seed, "Seed: image i draws from (seed, i)")->required();
  cmd->add_option("--out", j.out, "Output folder")->required();
  cmd->add_option("--split", j.split, "Split name: SPLIT/ folders and coco_SPLIT.json")->capture_default_str();
  cmd->add_option("--size", args->size, "WIDTHxHEIGHT of every image")->capture_default_str();
  cmd->add_option("--blend", args->blend, "none, gaussian, poisson, or mixed (each paste draws one)")->capture_default_str();
  cmd->add_flag("--no-colour-jitter", args->no_jitter, "Paste the cut-outs' colours as photographed");
  cmd->add_option("--min-visible-fraction", j.min_visible_fraction,
                  "Flag objects seen over less than this share of the image as ignore (iscrowd)")->capture_default_str();
  cmd->add_option("--catalog", args->catalog, "Object catalog (YAML)")->capture_default_str();
  cmd->add_option("--threads", j.threads, "Images made in parallel (0: all cores)");
  cmd->add_option("--shard", args->shard, "K/N: make only images i with i mod N = K");
  cmd->add_flag("--resume", j.resume, "Continue an interrupted run, keeping complete images");
  cmd->add_flag("--quiet", j.quiet, "No progress line");
  cmd->callback([args] {
    PasteGenerateJob job = args->job;
    std::tie(job.settings.width, job.settings.height) = sizeArgument("--size", args->size);
    if (job.settings.width < 32 || job.settings.height < 32 || job.settings.width > 4096 || job.settings.height > 4096)
      throw InputError("--size", "", "must be 32..4096 a side");
    const auto blend = blendNamed(args->blend);
    if (!blend) throw InputError("--blend", "", "must be none, gaussian, poisson or mixed, got '" + args->blend + "'");
    job.settings.blend = *blend;
    job.settings.colour_jitter = !args->no_jitter;
    if (!args->shard.empty()) std::tie(job.shard_index, job.shard_count) = shardArgument(args->shard);
    const PasteGenerateReport r = runPasteGenerate(job, Catalog::load(args->catalog));
    std::cout << "made " << r.made << " images, kept " << r.kept << ", " << r.missing << " left for other shards; "
              << (r.merged ? "merged COCO-amodal annotations" : "not merged yet") << "; " << r.cutouts << " cut-outs ("
              << r.rejected << " rejected), " << r.backgrounds << " backgrounds; " << r.covered << " of " << r.pasted
              << " pastes covered entirely (flagged ignore)\n";
  });
}

void addPhotos(CLI::App& paste) {
  struct Args {
    PastePhotosJob job;
    std::string catalog = defaultCatalog(), classes, background = "white", size = "480x360";
  };
  auto args = std::make_shared<Args>();
  PastePhotosJob& j = args->job;
  CLI::App* cmd = paste.add_subcommand("photos", "Render photos of the catalog's objects on a plain background, and background textures");
  cmd->add_option("--out", j.out, "Folder for photos/CLASS/view_NN.png and backgrounds/texture_NN.png")->required();
  cmd->add_option("--views", j.views, "Photos per class")->capture_default_str();
  cmd->add_option("--size", args->size, "WIDTHxHEIGHT of a photo")->capture_default_str();
  cmd->add_option("--background", args->background, "white, black or green")->capture_default_str();
  cmd->add_option("--classes", args->classes, "Classes, comma-separated (default: every class of the catalog)");
  cmd->add_option("--backgrounds", j.backgrounds, "Background textures to make (800 x 600)")->capture_default_str();
  cmd->add_option("--seed", j.seed, "Seed")->capture_default_str();
  cmd->add_option("--catalog", args->catalog, "Object catalog (YAML)")->capture_default_str();
  cmd->add_option("--threads", j.threads, "Photos rendered in parallel (0: all cores)");
  cmd->callback([args] {
    PastePhotosJob job = args->job;
    std::tie(job.width, job.height) = sizeArgument("--size", args->size);
    const auto b = backdropNamed(args->background);
    if (!b) throw InputError("--background", "", "must be white, black or green, got '" + args->background + "'");
    job.backdrop = *b;
    std::stringstream list(args->classes);
    for (std::string c; std::getline(list, c, ',');)
      if (!c.empty()) job.classes.push_back(c);
    const Catalog catalog = Catalog::load(args->catalog);
    runPastePhotos(job, catalog);
    std::cout << "rendered " << job.views << " photos of " << (job.classes.empty() ? catalog.classes().size() : job.classes.size())
              << " classes into " << job.out << "/photos and " << job.backgrounds << " textures into " << job.out << "/backgrounds\n";
  });
}

}  // namespace

void addPaste(CLI::App& app) {
  CLI::App* paste = app.add_subcommand("paste", "The 2D cut-and-paste dataset tool: full-shape datasets from object photos");
  paste->require_subcommand(1);
  addExtract(*paste);
  addGenerate(*paste);
  addPhotos(*paste);
}

}  // namespace pilepick::cli
