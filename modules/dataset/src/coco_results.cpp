#include "pilepick/dataset/coco_results.h"

#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "pilepick/core/error.h"
#include "json_io.h"

namespace pilepick {
using nlohmann::json;

std::vector<PredictionRecord> readCocoResults(const std::string& path) {
  const json j = readJsonFile(path);
  if (!j.is_array()) throw InputError(path, "", "expected a list of predictions (COCO results format)");
  std::vector<PredictionRecord> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string f = "[" + std::to_string(i) + "]";
    const json& p = j[i];
    try {
      PredictionRecord r;
      r.image_id = p.at("image_id").get<long>();
      r.category_id = p.at("category_id").get<int>();
      r.score = p.value("score", 1.0f);
      r.mask = readRleJson(p.at("segmentation"), path, f + ".segmentation");
      if (p.contains("visible_mask")) r.visible = readRleJson(p["visible_mask"], path, f + ".visible_mask");
      out.push_back(std::move(r));
    } catch (const json::exception& e) {
      throw InputError(path, f, std::string("malformed prediction (") + e.what() + ")");
    }
  }
  return out;
}

std::string encodeCocoResults(const std::vector<PredictionRecord>& records) {
  json j = json::array();
  for (const PredictionRecord& r : records) {
    json p = {{"image_id", r.image_id}, {"category_id", r.category_id}, {"score", r.score}, {"segmentation", rleJson(r.mask)}};
    if (!r.visible.counts.empty()) p["visible_mask"] = rleJson(r.visible);
    j.push_back(p);
  }
  return j.dump() + "\n";
}

}  // namespace pilepick
