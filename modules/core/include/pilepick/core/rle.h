#pragma once
/// \file
/// \brief Run-length encoded masks as COCO writes them: runs counted down the columns
/// (column-major), starting with a run of background, and the compact string form of
/// pycocotools (`counts` as text).
#include <cstdint>
#include <string>
#include <vector>

#include "pilepick/core/mask.h"

namespace pilepick {

/// \brief COCO RLE: alternating runs of 0 and 1 over the mask read column by column.
struct Rle {
  int height = 0;
  int width = 0;
  std::vector<std::uint32_t> counts;
  bool operator==(const Rle& o) const { return height == o.height && width == o.width && counts == o.counts; }
};

/// \brief Encodes a mask (nonzero = inside).
Rle encodeRle(const Mask& mask);

/// \brief Decodes to a 0/1 mask. Throws std::invalid_argument when the runs do not add
/// up to height x width.
Mask decodeRle(const Rle& rle);

/// \brief pycocotools' compact string of the counts (LEB128-like, 5 bits a character,
/// from the third run on as the difference to the run two before).
std::string rleCountsToString(const std::vector<std::uint32_t>& counts);

/// \brief The counts of a compact string. Throws std::invalid_argument on a truncated or
/// malformed string.
std::vector<std::uint32_t> rleCountsFromString(const std::string& s);

/// \brief Set pixels.
std::uint64_t rleArea(const Rle& rle);

/// \brief Pixels set in both.
std::uint64_t rleIntersection(const Rle& a, const Rle& b);

}  // namespace pilepick
