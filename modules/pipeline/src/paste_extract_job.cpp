#include "pilepick/pipeline/paste_extract_job.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "pilepick/config/extract_config.h"
#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"
#include "pilepick/paste/extract.h"
#include "pilepick/paste/photo.h"
#include "pilepick/paste/review_sheet.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/viz/png.h"

namespace pilepick {
namespace {

namespace fs = std::filesystem;

// The photos of every class folder, sorted, all checked before anything is written.
std::map<std::string, std::vector<fs::path>> photoFolders(const fs::path& photos, const Catalog& catalog) {
  if (!fs::is_directory(photos)) throw InputError(photos.string(), "", "is not a folder of class folders");
  std::map<std::string, std::vector<fs::path>> by_class;
  for (const auto& e : fs::directory_iterator(photos)) {
    if (!e.is_directory()) continue;
    const std::string name = e.path().filename().string();
    if (!catalog.find(name))
      throw InputError(e.path().string(), "", "is not a class of the catalog (a class folder is named after its class)");
    std::vector<fs::path>& files = by_class[name];
    for (const auto& f : fs::directory_iterator(e.path()))
      if (f.is_regular_file() && isPhotoFile(f.path().string())) files.push_back(f.path());
    if (files.empty()) throw InputError(e.path().string(), "", "holds no photos (.png, .jpg, .jpeg)");
    std::sort(files.begin(), files.end());
  }
  if (by_class.empty()) throw InputError(photos.string(), "", "holds no class folders");
  return by_class;
}

std::string reviewHtml(const nlohmann::json& objects) {
  std::string rows;
  for (const auto& o : objects) {
    const std::string doubt = o["doubt"].get<std::string>(), name = o["name"].get<std::string>();
    rows += "<tr" + std::string(doubt.empty() ? "" : " class=doubt") + "><td>" + name + "</td><td><a href=\"file://" +
            o["photo"].get<std::string>() + "\">photo</a></td><td>" +
            (o["cutout"].is_null() ? std::string("-") : "<img src=\"" + o["cutout"].get<std::string>() + "\">") + "</td><td>" +
            (o["mask"].is_null() ? std::string("-") : "<img src=\"" + o["mask"].get<std::string>() + "\">") + "</td><td>" +
            (doubt.empty() ? "ok" : doubt) + "</td></tr>\n";
  }
  return "<!doctype html><meta charset=utf-8><title>pilepick paste extract: review</title>\n"
         "<style>body{font-family:sans-serif}img{max-height:96px;background:#888}tr.doubt td{background:#fdd}"
         "td{padding:4px;border-bottom:1px solid #ccc}</style>\n"
         "<h1>Extracted objects</h1><p>Add CLASS/NAME to rejected.txt to leave an object out of <code>paste "
         "generate</code>; remove a line to keep one. Red rows look doubtful and are listed there already.</p>\n"
         "<table><tr><th>object</th><th>photo</th><th>cut-out</th><th>mask</th><th>check</th></tr>\n" + rows + "</table>\n";
}

}  // namespace

PasteExtractReport runPasteExtract(const PasteExtractJob& job, const Catalog& catalog) {
  const ExtractSettings settings = loadExtractConfig(job.config);
  const auto by_class = photoFolders(job.photos, catalog);
  const fs::path out = job.out;
  const bool fresh = !fs::exists(out);
  PasteExtractReport report;
  report.classes = static_cast<int>(by_class.size());
  nlohmann::json objects = nlohmann::json::array();
  std::vector<ReviewRow> rows;
  std::string rejected =
      "# paste generate leaves out the objects listed here, one CLASS/NAME per line ('#' starts a comment).\n"
      "# paste extract listed those whose masks look doubtful; remove a line to keep one, add one to reject it.\n";
  try {
    for (const auto& [class_name, files] : by_class) {
      for (const fs::path& file : files) {
        const Image<std::uint8_t> photo = readPhoto(file.string());
        const Extraction e = extractObject(photo, settings);
        const std::string name = class_name + "/" + file.stem().string();
        nlohmann::json o = {{"name", name}, {"class", class_name}, {"photo", fs::absolute(file).lexically_normal().string()},
                            {"box", {e.box.x, e.box.y, e.box.width, e.box.height}}, {"area", countPixels(e.mask)},
                            {"doubt", e.doubt}, {"cutout", nullptr}, {"mask", nullptr}};
        if (e.box.width > 0) {
          Image<std::uint8_t> cut(e.box.width, e.box.height, 3, 0);
          Mask m(e.box.width, e.box.height, 1, 0);
          for (int y = 0; y < e.box.height; ++y)
            for (int x = 0; x < e.box.width; ++x) {
              const bool on = e.mask.at(e.box.x + x, e.box.y + y) != 0;
              m.at(x, y) = on ? 255 : 0;
              for (int c = 0; c < 3 && on; ++c) cut.at(x, y, c) = photo.at(e.box.x + x, e.box.y + y, c);
            }
          o["cutout"] = name + ".png";
          o["mask"] = name + ".mask.png";
          writeFileAtomically(out / (name + ".png"), encodePng(cut));
          writeFileAtomically(out / (name + ".mask.png"), encodePng(m));
        }
        if (!e.doubt.empty()) {
          ++report.doubtful;
          rejected += name + "  # " + e.doubt + "\n";
        }
        rows.push_back(reviewRow(name, e.doubt, photo, e.mask));
        objects.push_back(o);
        ++report.photos;
      }
    }
  } catch (const InputError&) {
    if (fresh) fs::remove_all(out);  // nothing half-made is left behind
    throw;
  }
  writeFileAtomically(out / "review.png", encodePng(reviewSheet(rows)));
  writeFileAtomically(out / "review.html", reviewHtml(objects));
  if (!fs::exists(out / "rejected.txt")) writeFileAtomically(out / "rejected.txt", rejected);
  writeFileAtomically(out / "objects.json",
                      nlohmann::json({{"generator", "pilepick paste extract"}, {"background", toString(settings.backdrop)},
                                      {"objects", objects}}).dump(1) + "\n");
  return report;
}

}  // namespace pilepick
