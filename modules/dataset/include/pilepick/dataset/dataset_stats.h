#pragma once
/// \file
/// \brief The Dataset Statistical Tool of the thesis: how occluded a dataset's objects
/// are, how often each class appears, and how large full and visible masks are.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace pilepick {

class Catalog;

/// \brief What the statistics need of one annotated object.
struct StatsObject {
  int class_id = 0;
  std::string class_name;
  std::uint64_t full_px = 0;
  std::uint64_t visible_px = 0;
  std::uint64_t image_px = 0;
};

/// \brief A histogram over [lo, hi) in equal bins, with under- and overflow counted in the
/// first and last bin.
struct Histogram {
  double lo = 0, hi = 1;
  std::vector<std::uint64_t> counts;
};

/// \brief The numbers of the Dataset Statistical Tool.
struct DatasetStats {
  std::uint64_t images = 0;
  std::uint64_t objects = 0;
  std::uint64_t non_occluded = 0;  ///< visible / full > 95 %: "almost non-occluded"
  std::uint64_t occluded = 0;      ///< the rest, fully hidden included
  std::uint64_t hidden = 0;        ///< visible area 0
  std::uint64_t bad_masks = 0;     ///< visible area below 0.75 % of the image
  std::map<std::string, std::uint64_t> class_count;
  std::map<std::string, double> class_mean_visible_ratio;  ///< mean of visible / full per class
  double mean_full_px = 0, mean_visible_px = 0, mean_visible_ratio = 0;
  Histogram full_px, visible_px, visible_ratio, visible_image_ratio;
};

/// \brief Reads the objects of a COCO-amodal file. Throws InputError naming the field.
std::vector<StatsObject> readCocoAmodalObjects(const std::string& path, std::uint64_t* images = nullptr);

/// \brief Reads the objects of a BOP dataset folder (every split's scene_gt_info.json),
/// checking that every listed mask exists with the image's size. Class names come from
/// `catalog` by id. Throws InputError naming the file and the field.
std::vector<StatsObject> readBopObjects(const std::string& root, const Catalog& catalog,
                                        std::uint64_t* images = nullptr);

/// \brief The statistics of `objects` over `images` images.
DatasetStats computeStats(const std::vector<StatsObject>& objects, std::uint64_t images);

/// \brief stats.json.
std::string statsJson(const DatasetStats& stats);

/// \brief stats.html: a self-contained page with the numbers and inline-SVG histograms.
std::string statsHtml(const DatasetStats& stats, const std::string& title);

}  // namespace pilepick
