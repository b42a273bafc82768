#include "pilepick/viz/view_page.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include <nlohmann/json.hpp>

namespace pilepick {
namespace embedded {
extern const std::string_view kViewPageTemplate;
extern const std::string_view kThreeJs;
}  // namespace embedded

namespace {

using nlohmann::ordered_json;

// Large arrays travel as base64 of little-endian typed arrays: a third of the size of
// JSON numbers, and the page reads them without parsing.
std::string base64(const void* data, std::size_t bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((bytes + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes; i += 3) {
    const unsigned a = p[i], b = i + 1 < bytes ? p[i + 1] : 0, c = i + 2 < bytes ? p[i + 2] : 0;
    const unsigned n = a << 16 | b << 8 | c;
    out += kDigits[n >> 18 & 63];
    out += kDigits[n >> 12 & 63];
    out += i + 1 < bytes ? kDigits[n >> 6 & 63] : '=';
    out += i + 2 < bytes ? kDigits[n & 63] : '=';
  }
  return out;
}

double rounded(double v) { return std::isfinite(v) ? std::round(v * 1e6) / 1e6 + 0.0 : 0.0; }

ordered_json colour(const Rgb& c) { return {c[0], c[1], c[2]}; }

ordered_json blocks(const std::vector<ViewBlock>& blocks) {
  std::vector<float> centres, sizes;
  std::vector<std::uint8_t> colours;
  std::vector<std::int32_t> labels;
  for (const ViewBlock& b : blocks) {
    centres.insert(centres.end(), {b.centre.x(), b.centre.y(), b.centre.z()});
    // The page draws cubes; a block's largest edge keeps it covering what it stands for.
    sizes.push_back(b.size.maxCoeff());
    colours.insert(colours.end(), b.colour.begin(), b.colour.end());
    labels.push_back(b.label);
  }
  return {{"count", blocks.size()},
          {"centres", base64(centres.data(), centres.size() * sizeof(float))},
          {"sizes", base64(sizes.data(), sizes.size() * sizeof(float))},
          {"colours", base64(colours.data(), colours.size())},
          {"labels", base64(labels.data(), labels.size() * sizeof(std::int32_t))}};
}

ordered_json layerJson(const ViewLayer& layer) {
  ordered_json boxes = ordered_json::array();
  for (const ViewBox& b : layer.boxes) {
    const Eigen::Quaterniond q = b.box.rotation.normalized();
    boxes.push_back({{"center", {rounded(b.box.center.x()), rounded(b.box.center.y()), rounded(b.box.center.z())}},
                     {"size", {rounded(b.box.size.x()), rounded(b.box.size.y()), rounded(b.box.size.z())}},
                     {"quaternion", {rounded(q.w()), rounded(q.x()), rounded(q.y()), rounded(q.z())}},
                     {"colour", colour(b.colour)},
                     {"label", b.label}});
  }
  ordered_json tubes = ordered_json::array();
  for (const ViewTube& t : layer.tubes) {
    ordered_json points = ordered_json::array();
    for (const Eigen::Vector3f& p : t.points) points.push_back({rounded(p.x()), rounded(p.y()), rounded(p.z())});
    tubes.push_back({{"points", points}, {"radius", rounded(t.radius)}, {"colour", colour(t.colour)}});
  }
  return {{"name", layer.name}, {"opacity", rounded(layer.opacity)}, {"visible", layer.visible},
          {"cubes", blocks(layer.blocks)}, {"boxes", boxes}, {"tubes", tubes}};
}

void replaceOnce(std::string& text, std::string_view placeholder, std::string_view with) {
  const std::size_t at = text.find(placeholder);
  if (at == std::string::npos) throw std::logic_error("view page template lacks " + std::string(placeholder));
  text.replace(at, placeholder.size(), with);
}

}  // namespace

std::string encodeViewPage(const ViewScene& scene) {
  ordered_json j;
  j["title"] = scene.title;
  const Eigen::AlignedBox3f b = scene.bounds();
  const Eigen::Vector3f lo = b.isEmpty() ? Eigen::Vector3f::Zero() : b.min();
  const Eigen::Vector3f hi = b.isEmpty() ? Eigen::Vector3f::Zero() : b.max();
  j["bounds"] = {{"min", {rounded(lo.x()), rounded(lo.y()), rounded(lo.z())}},
                 {"max", {rounded(hi.x()), rounded(hi.y()), rounded(hi.z())}}};
  j["labels"] = scene.labels;
  ordered_json legend = ordered_json::array();
  for (const LegendEntry& e : scene.legend) legend.push_back({{"colour", colour(e.colour)}, {"text", e.text}});
  j["legend"] = legend;
  j["notes"] = scene.notes;
  ordered_json layers = ordered_json::array();
  for (const ViewLayer& layer : scene.layers) layers.push_back(layerJson(layer));
  j["layers"] = layers;
  // Inside a <script>, "</script>" or "<!--" in a string would end or change it: JSON
  // allows '<' only inside strings, where \u003c means the same.
  std::string data;
  for (const char c : j.dump()) {
    if (c == '<')
      data += "\\u003c";
    else
      data += c;
  }
  std::string page(embedded::kViewPageTemplate);
  replaceOnce(page, "/*@DATA@*/", data);
  replaceOnce(page, "/*@THREE@*/", embedded::kThreeJs);  // last: three.js is not searched
  return page;
}

}  // namespace pilepick
