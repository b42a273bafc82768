#include "pilepick/core/rle.h"

#include <algorithm>
#include <stdexcept>

namespace pilepick {

Rle encodeRle(const Mask& mask) {
  Rle r;
  r.height = mask.height;
  r.width = mask.width;
  std::uint8_t current = 0;
  std::uint32_t run = 0;
  for (int u = 0; u < mask.width; ++u)
    for (int v = 0; v < mask.height; ++v) {
      const std::uint8_t value = mask.at(u, v) ? 1 : 0;
      if (value != current) {
        r.counts.push_back(run);
        run = 0;
        current = value;
      }
      ++run;
    }
  r.counts.push_back(run);
  return r;
}

Mask decodeRle(const Rle& rle) {
  std::uint64_t total = 0;
  for (auto c : rle.counts) total += c;
  if (rle.height < 0 || rle.width < 0 || total != static_cast<std::uint64_t>(rle.height) * rle.width)
    throw std::invalid_argument("RLE runs add up to " + std::to_string(total) + " pixels, not " +
                                std::to_string(rle.height) + " x " + std::to_string(rle.width));
  Mask m(rle.width, rle.height);
  std::uint64_t i = 0;  // column-major position
  for (std::size_t k = 0; k < rle.counts.size(); ++k) {
    if (k % 2)
      for (std::uint64_t j = i; j < i + rle.counts[k]; ++j)
        m.at(static_cast<int>(j / rle.height), static_cast<int>(j % rle.height)) = 1;
    i += rle.counts[k];
  }
  return m;
}

std::string rleCountsToString(const std::vector<std::uint32_t>& counts) {
  std::string s;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    long long x = counts[i];
    if (i > 2) x -= counts[i - 2];
    bool more = true;
    while (more) {
      long long c = x & 0x1f;
      x >>= 5;  // arithmetic shift: negative differences stay negative
      more = (c & 0x10) ? x != -1 : x != 0;
      if (more) c |= 0x20;
      s.push_back(static_cast<char>(c + 48));
    }
  }
  return s;
}

std::vector<std::uint32_t> rleCountsFromString(const std::string& s) {
  std::vector<std::uint32_t> counts;
  std::size_t p = 0;
  while (p < s.size()) {
    long long x = 0;
    int k = 0;
    bool more = true;
    while (more) {
      if (p >= s.size()) throw std::invalid_argument("RLE string truncated");
      const int c = static_cast<unsigned char>(s[p]) - 48;
      if (c < 0 || c > 63) throw std::invalid_argument("RLE string has a character outside '0'..'o'");
      if (k > 6) throw std::invalid_argument("RLE string has a run too long");
      x |= static_cast<long long>(c & 0x1f) << (5 * k);
      more = (c & 0x20) != 0;
      ++p;
      ++k;
      if (!more && (c & 0x10)) x |= -(1LL << (5 * k));  // sign-extend
    }
    if (counts.size() > 2) x += counts[counts.size() - 2];
    if (x < 0 || x > 0xffffffffLL) throw std::invalid_argument("RLE string gives a negative or huge run");
    counts.push_back(static_cast<std::uint32_t>(x));
  }
  return counts;
}

std::uint64_t rleArea(const Rle& rle) {
  std::uint64_t a = 0;
  for (std::size_t k = 1; k < rle.counts.size(); k += 2) a += rle.counts[k];
  return a;
}

std::uint64_t rleIntersection(const Rle& a, const Rle& b) {
  // Walk both run lists together: each step advances to the nearer run boundary.
  std::uint64_t both = 0;
  std::size_t ia = 0, ib = 0;
  std::uint64_t left_a = a.counts.empty() ? 0 : a.counts[0], left_b = b.counts.empty() ? 0 : b.counts[0];
  while (ia < a.counts.size() && ib < b.counts.size()) {
    const std::uint64_t step = std::min(left_a, left_b);
    if ((ia % 2) && (ib % 2)) both += step;
    left_a -= step;
    left_b -= step;
    while (left_a == 0 && ++ia < a.counts.size()) left_a = a.counts[ia];
    while (left_b == 0 && ++ib < b.counts.size()) left_b = b.counts[ib];
  }
  return both;
}

}  // namespace pilepick
