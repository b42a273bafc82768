#pragma once
// Reading JSON files with one-line errors, and COCO's JSON form of an RLE mask,
// {"size": [h, w], "counts": "..."}, read with checks and written compact. Shared by
// the dataset module's readers and writers.
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "pilepick/core/error.h"
#include "pilepick/core/rle.h"

namespace pilepick {

/// The parsed file; InputError names the file, and the byte where parsing failed.
inline nlohmann::json readJsonFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", std::string("cannot open file (") + std::strerror(errno) + ")");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, "byte " + std::to_string(e.byte), "not valid JSON");
  } catch (const nlohmann::json::out_of_range&) {
    throw InputError(path, "", "not valid JSON (a number too large for any type)");
  }
}

/// Reads an RLE (compact string or list counts); `h`, `w` > 0 demand that size.
inline Rle readRleJson(const nlohmann::json& j, const std::string& path, const std::string& field, int h = 0, int w = 0) {
  if (!j.is_object() || !j.contains("size") || !j.contains("counts") || !j["size"].is_array() || j["size"].size() != 2)
    throw InputError(path, field, "expected an RLE {size: [h, w], counts}");
  Rle r;
  r.height = j["size"][0].get<int>();
  r.width = j["size"][1].get<int>();
  if (r.height <= 0 || r.width <= 0 || r.height > 8192 || r.width > 8192) throw InputError(path, field + ".size", "bad mask size");
  if (h > 0 && (r.height != h || r.width != w))
    throw InputError(path, field + ".size", "is " + std::to_string(r.height) + "x" + std::to_string(r.width) +
                                                 ", the image " + std::to_string(h) + "x" + std::to_string(w));
  try {
    r.counts = j["counts"].is_string() ? rleCountsFromString(j["counts"].get<std::string>())
                                       : j["counts"].get<std::vector<std::uint32_t>>();
  } catch (const std::exception& e) {
    throw InputError(path, field + ".counts", e.what());
  }
  std::uint64_t total = 0;
  for (auto c : r.counts) total += c;
  if (total != static_cast<std::uint64_t>(r.height) * r.width)
    throw InputError(path, field + ".counts", "runs do not add up to the mask size");
  return r;
}

inline nlohmann::json rleJson(const Rle& r) { return {{"size", {r.height, r.width}}, {"counts", rleCountsToString(r.counts)}}; }

}  // namespace pilepick
