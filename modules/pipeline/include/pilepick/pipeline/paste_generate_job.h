#pragma once
/// \file
/// \brief `pilepick paste generate`: a full-shape dataset of cut-and-paste images, in the
/// layout `dataset generate` writes (BOP scene folders of one view each, plus
/// coco_SPLIT.json), so that `dataset stats`, `train` and `eval` read it unchanged. Image i
/// draws all its randomness from (seed, i): the same bytes whatever the threads, shards or
/// interruptions.
#include <optional>
#include <string>

#include "pilepick/paste/compose.h"

namespace pilepick {

class Catalog;

struct PasteGenerateJob {
  std::string objects;      ///< a folder `paste extract` wrote (objects.json, rejected.txt, cut-outs)
  std::string backgrounds;  ///< a folder of background photos, each at least the images' size
  std::string out;
  std::string split = "train";
  int images = 0;
  std::uint64_t seed = 0;
  PasteSettings settings;   ///< per_image, size, blending, jitter
  double min_visible_fraction = 0.001;  ///< of the image: an object seen less is flagged ignore (iscrowd)
  int threads = 0;
  int shard_index = 0, shard_count = 1;
  bool resume = false, quiet = false;
};

struct PasteGenerateReport {
  int images = 0, made = 0, kept = 0, missing = 0;
  bool merged = false;
  int cutouts = 0, rejected = 0, backgrounds = 0;
  long pasted = 0, covered = 0;  ///< objects pasted by this run / of them, covered entirely by later pastes
};

/// \brief Throws InputError (nothing written) on a missing objects folder or objects.json,
/// no cut-out left after rejected.txt, an unreadable cut-out or background, a background
/// smaller than the images, no backgrounds, images or per_image below 1, a class not in
/// `catalog`, and on an output folder holding something else.
PasteGenerateReport runPasteGenerate(const PasteGenerateJob& job, const Catalog& catalog);

}  // namespace pilepick
