#include "pilepick/dataset/dataset_stats.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "json_io.h"
#include "pilepick/core/error.h"
#include "pilepick/core/file_names.h"
#include "pilepick/scene/catalog.h"

namespace pilepick {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr double kNonOccluded = 0.95;   // visible / full above this: "almost non-occluded"
constexpr double kBadVisible = 0.0075;  // visible / image below this: a useless mask (thesis)

std::uint64_t count(const json& j, const std::string& path, const std::string& field) {
  if (!j.is_number_integer() || j.get<long long>() < 0) throw InputError(path, field, "expected a non-negative integer");
  return j.get<std::uint64_t>();
}

const json& at(const json& j, const std::string& key, const std::string& path, const std::string& field) {
  if (!j.is_object() || !j.contains(key)) throw InputError(path, field.empty() ? key : field + "." + key, "missing");
  return j.at(key);
}

// Width and height from a PNG's header, without decoding it.
std::pair<long, long> pngSize(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  unsigned char h[24] = {};
  if (!in.read(reinterpret_cast<char*>(h), 24) || std::memcmp(h + 1, "PNG", 3) != 0)
    throw InputError(p.string(), "", "missing or not a PNG image");
  auto be = [&](int o) { return (long{h[o]} << 24) | (long{h[o + 1]} << 16) | (long{h[o + 2]} << 8) | long{h[o + 3]}; };
  return {be(16), be(20)};
}

Histogram histogram(const std::vector<double>& values, double lo, double hi, int bins) {
  Histogram h{lo, hi, std::vector<std::uint64_t>(bins, 0)};
  for (double v : values) {
    const int b = static_cast<int>(std::floor((v - lo) / (hi - lo) * bins));
    ++h.counts[std::clamp(b, 0, bins - 1)];
  }
  return h;
}

json histogramJson(const Histogram& h) { return {{"lo", h.lo}, {"hi", h.hi}, {"counts", h.counts}}; }

std::string svgHistogram(const Histogram& h, const std::string& title, const std::string& axis, bool percent) {
  const int width = 420, height = 180, left = 40, bottom = 30;
  const std::uint64_t peak = std::max<std::uint64_t>(1, *std::max_element(h.counts.begin(), h.counts.end()));
  const double bar = static_cast<double>(width - left - 10) / h.counts.size();
  std::ostringstream s;
  s << "<figure><figcaption>" << title << "</figcaption><svg width='" << width << "' height='" << height
    << "' role='img'><line x1='" << left << "' y1='" << height - bottom << "' x2='" << width - 10 << "' y2='"
    << height - bottom << "' stroke='#555'/>";
  for (std::size_t b = 0; b < h.counts.size(); ++b) {
    const double bh = (height - bottom - 20.0) * h.counts[b] / peak;
    const double x = left + b * bar;
    s << "<rect x='" << x + 1 << "' y='" << height - bottom - bh << "' width='" << bar - 2 << "' height='" << bh
      << "' fill='#3b7dd8'><title>" << h.counts[b] << "</title></rect>";
    if (h.counts[b])
      s << "<text x='" << x + bar / 2 << "' y='" << height - bottom - bh - 3
        << "' font-size='9' text-anchor='middle'>" << h.counts[b] << "</text>";
  }
  for (int t = 0; t <= 4; ++t) {
    const double v = h.lo + (h.hi - h.lo) * t / 4;
    std::ostringstream label;
    if (percent)
      label << std::lround(v * 100) << "%";
    else
      label << std::lround(v);
    s << "<text x='" << left + (width - left - 10) * t / 4.0 << "' y='" << height - bottom + 14
      << "' font-size='10' text-anchor='middle'>" << label.str() << "</text>";
  }
  s << "<text x='" << (width + left) / 2 << "' y='" << height - 2 << "' font-size='10' text-anchor='middle'>" << axis
    << "</text></svg></figure>\n";
  return s.str();
}

}  // namespace

std::vector<StatsObject> readCocoAmodalObjects(const std::string& path, std::uint64_t* images) {
  const json j = readJsonFile(path);
  std::map<long long, std::uint64_t> image_px;
  const json& imgs = at(j, "images", path, "");
  if (!imgs.is_array()) throw InputError(path, "images", "expected a list");
  for (std::size_t i = 0; i < imgs.size(); ++i) {
    const std::string f = "images[" + std::to_string(i) + "]";
    image_px[at(imgs[i], "id", path, f).get<long long>()] =
        count(at(imgs[i], "width", path, f), path, f + ".width") * count(at(imgs[i], "height", path, f), path, f + ".height");
  }
  std::map<long long, std::string> names;
  for (const auto& c : at(j, "categories", path, "")) names[c.at("id").get<long long>()] = c.value("name", "");
  std::vector<StatsObject> out;
  const json& anns = at(j, "annotations", path, "");
  for (std::size_t i = 0; i < anns.size(); ++i) {
    const std::string f = "annotations[" + std::to_string(i) + "]";
    const json& a = anns[i];
    StatsObject o;
    o.class_id = static_cast<int>(at(a, "category_id", path, f).get<long long>());
    if (!names.count(o.class_id)) throw InputError(path, f + ".category_id", "not among the categories");
    o.class_name = names[o.class_id];
    o.full_px = count(at(a, "area", path, f), path, f + ".area");
    o.visible_px = count(at(a, "visible_area", path, f), path, f + ".visible_area");
    if (o.visible_px > o.full_px) throw InputError(path, f + ".visible_area", "larger than the full area");
    const long long image = at(a, "image_id", path, f).get<long long>();
    if (!image_px.count(image)) throw InputError(path, f + ".image_id", "no such image");
    o.image_px = image_px[image];
    out.push_back(o);
  }
  if (images) *images = image_px.size();
  return out;
}

std::vector<StatsObject> readBopObjects(const std::string& root, const Catalog& catalog, std::uint64_t* images) {
  if (!fs::is_directory(root)) throw InputError(root, "", "not a folder");
  std::vector<fs::path> scenes;
  for (const auto& split : fs::directory_iterator(root)) {
    if (!split.is_directory() || split.path().filename() == "models") continue;
    for (const auto& scene : fs::directory_iterator(split.path()))
      if (scene.is_directory() && fs::exists(scene.path() / "rgb")) scenes.push_back(scene.path());
  }
  if (scenes.empty()) throw InputError(root, "", "no BOP scene folders (SPLIT/NNNNNN/rgb)");
  std::sort(scenes.begin(), scenes.end());
  std::vector<StatsObject> out;
  std::uint64_t n_images = 0;
  for (const fs::path& scene : scenes) {
    const std::string info_path = (scene / "scene_gt_info.json").string();
    const std::string gt_path = (scene / "scene_gt.json").string();
    const std::string cam_path = (scene / "scene_camera.json").string();
    for (const auto& p : {info_path, gt_path, cam_path})
      if (!fs::exists(p)) throw InputError(p, "", "missing: the scene folder is incomplete");
    const json info = readJsonFile(info_path), gt = readJsonFile(gt_path), cam = readJsonFile(cam_path);
    for (const auto& [im, objects] : info.items()) {
      ++n_images;
      const json& c = at(cam, im, cam_path, "");
      const long w = static_cast<long>(count(at(c, "width", cam_path, im), cam_path, im + ".width"));
      const long h = static_cast<long>(count(at(c, "height", cam_path, im), cam_path, im + ".height"));
      const json& gts = at(gt, im, gt_path, "");
      if (!objects.is_array() || !gts.is_array() || gts.size() != objects.size())
        throw InputError(info_path, im, "object list differs from scene_gt.json");
      for (std::size_t k = 0; k < objects.size(); ++k) {
        const std::string f = im + "[" + std::to_string(k) + "]";
        StatsObject o;
        o.class_id = static_cast<int>(at(gts[k], "obj_id", gt_path, f).get<long long>());
        const ObjectClass* cls = catalog.findId(o.class_id);
        o.class_name = cls ? cls->name : "obj_" + std::to_string(o.class_id);
        o.full_px = count(at(objects[k], "px_count_all", info_path, f), info_path, f + ".px_count_all");
        o.visible_px = count(at(objects[k], "px_count_visib", info_path, f), info_path, f + ".px_count_visib");
        o.image_px = static_cast<std::uint64_t>(w) * h;
        const std::string name = padded6(std::stol(im)) + "_" + padded6(static_cast<long>(k)) + ".png";
        for (const char* folder : {"mask", "mask_visib"}) {
          const fs::path mask = scene / folder / name;
          const auto [mw, mh] = pngSize(mask);
          if (mw != w || mh != h)
            throw InputError(mask.string(), "", "mask is " + std::to_string(mw) + "x" + std::to_string(mh) +
                                                    ", the image " + std::to_string(w) + "x" + std::to_string(h));
        }
        out.push_back(o);
      }
    }
  }
  if (images) *images = n_images;
  return out;
}

DatasetStats computeStats(const std::vector<StatsObject>& objects, std::uint64_t images) {
  DatasetStats s;
  s.images = images;
  s.objects = objects.size();
  std::vector<double> full, visible, ratio, image_ratio;
  std::map<std::string, std::pair<double, std::uint64_t>> class_ratio;
  std::uint64_t max_full = 1;
  for (const StatsObject& o : objects) {
    const double r = o.full_px ? static_cast<double>(o.visible_px) / o.full_px : 0.0;
    const double ir = o.image_px ? static_cast<double>(o.visible_px) / o.image_px : 0.0;
    s.non_occluded += r > kNonOccluded;
    s.occluded += r <= kNonOccluded;
    s.hidden += o.visible_px == 0;
    s.bad_masks += ir < kBadVisible;
    ++s.class_count[o.class_name];
    class_ratio[o.class_name].first += r;
    ++class_ratio[o.class_name].second;
    full.push_back(static_cast<double>(o.full_px));
    visible.push_back(static_cast<double>(o.visible_px));
    ratio.push_back(r);
    image_ratio.push_back(ir);
    max_full = std::max(max_full, o.full_px);
  }
  for (const auto& [name, sum] : class_ratio) s.class_mean_visible_ratio[name] = sum.first / sum.second;
  auto mean = [](const std::vector<double>& v) {
    double t = 0;
    for (double x : v) t += x;
    return v.empty() ? 0.0 : t / v.size();
  };
  s.mean_full_px = mean(full);
  s.mean_visible_px = mean(visible);
  s.mean_visible_ratio = mean(ratio);
  // Pixel histograms span 0 .. the largest full mask, rounded up to a thousand pixels.
  const double top = std::ceil(max_full / 1000.0) * 1000.0;
  s.full_px = histogram(full, 0, top, 20);
  s.visible_px = histogram(visible, 0, top, 20);
  s.visible_ratio = histogram(ratio, 0, 1, 20);  // 1.0 falls in the last bin
  s.visible_image_ratio = histogram(image_ratio, 0, 0.15, 20);  // first bin: below 0.75 %
  return s;
}

std::string statsJson(const DatasetStats& s) {
  json classes = json::object();
  for (const auto& [name, n] : s.class_count)
    classes[name] = {{"count", n}, {"mean_visible_ratio", s.class_mean_visible_ratio.at(name)}};
  const json j = {{"images", s.images},
                  {"objects", s.objects},
                  {"non_occluded", s.non_occluded},
                  {"occluded", s.occluded},
                  {"fully_hidden", s.hidden},
                  {"fully_hidden_share", s.objects ? static_cast<double>(s.hidden) / s.objects : 0.0},
                  {"bad_masks", s.bad_masks},
                  {"thresholds", {{"non_occluded_visible_ratio", kNonOccluded}, {"bad_visible_image_ratio", kBadVisible}}},
                  {"mean_full_px", s.mean_full_px},
                  {"mean_visible_px", s.mean_visible_px},
                  {"mean_visible_ratio", s.mean_visible_ratio},
                  {"classes", classes},
                  {"histograms",
                   {{"full_px", histogramJson(s.full_px)},
                    {"visible_px", histogramJson(s.visible_px)},
                    {"visible_ratio", histogramJson(s.visible_ratio)},
                    {"visible_image_ratio", histogramJson(s.visible_image_ratio)}}}};
  return j.dump(2) + "\n";
}

std::string statsHtml(const DatasetStats& s, const std::string& title) {
  auto pct = [&](std::uint64_t n) {
    std::ostringstream o;
    o.precision(3);
    o << (s.objects ? 100.0 * n / s.objects : 0.0) << " %";
    return o.str();
  };
  std::ostringstream h;
  h << "<!doctype html><html><head><meta charset='utf-8'><title>" << title << " — dataset statistics</title>"
    << "<style>body{font-family:sans-serif;margin:2em;max-width:900px}table{border-collapse:collapse}"
    << "td,th{padding:2px 10px;border-bottom:1px solid #ddd;text-align:right}th:first-child,td:first-child{text-align:left}"
    << "figure{display:inline-block;margin:0 1em 1em 0}figcaption{font-weight:bold}</style></head><body>\n"
    << "<h1>" << title << "</h1>\n<table>"
    << "<tr><td>images</td><td>" << s.images << "</td></tr>"
    << "<tr><td>objects</td><td>" << s.objects << "</td></tr>"
    << "<tr><td>non-occluded (visible &gt; 95 % of full)</td><td>" << s.non_occluded << " (" << pct(s.non_occluded) << ")</td></tr>"
    << "<tr><td>occluded</td><td>" << s.occluded << " (" << pct(s.occluded) << ")</td></tr>"
    << "<tr><td>fully hidden</td><td>" << s.hidden << " (" << pct(s.hidden) << ")</td></tr>"
    << "<tr><td>bad masks (visible &lt; 0.75 % of the image)</td><td>" << s.bad_masks << " (" << pct(s.bad_masks) << ")</td></tr>"
    << "<tr><td>mean full / visible mask</td><td>" << std::lround(s.mean_full_px) << " / " << std::lround(s.mean_visible_px) << " px</td></tr>"
    << "<tr><td>mean visible / full</td><td>" << std::lround(100 * s.mean_visible_ratio) << " %</td></tr></table>\n";
  h << svgHistogram(s.visible_ratio, "Visible / full, per object", "visible fraction", true)
    << svgHistogram(s.visible_image_ratio, "Visible / image, per object (first bin: bad masks)", "share of the image", true)
    << svgHistogram(s.full_px, "Full mask size", "pixels", false)
    << svgHistogram(s.visible_px, "Visible mask size", "pixels", false);
  h << "<h2>Classes</h2><table><tr><th>class</th><th>objects</th><th>share</th><th>mean visible / full</th></tr>";
  for (const auto& [name, n] : s.class_count)
    h << "<tr><td>" << name << "</td><td>" << n << "</td><td>" << pct(n) << "</td><td>"
      << std::lround(100 * s.class_mean_visible_ratio.at(name)) << " %</td></tr>";
  h << "</table></body></html>\n";
  return h.str();
}

}  // namespace pilepick
