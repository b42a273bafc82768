#include "octree_format.h"

#include <cmath>
#include <cstring>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include "pilepick/core/error.h"

namespace pilepick::occupancy_detail {
namespace {

const std::string kBinaryHeader = "# Octomap OcTree binary file";
const std::string kFullHeader = "# Octomap OcTree file";

OctreeHeader parseHeader(const std::string& file, const std::string& bytes) {
  std::size_t pos = 0;
  const auto nextLine = [&](std::string& line) {
    if (pos >= bytes.size()) return false;
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    line = bytes.substr(pos, end - pos);
    pos = std::min(end + 1, bytes.size());
    return true;
  };
  std::string line;
  nextLine(line);
  OctreeHeader h;
  if (line.compare(0, kBinaryHeader.size(), kBinaryHeader) == 0)
    h.binary = true;
  else if (line.compare(0, kFullHeader.size(), kFullHeader) != 0)
    throw InputError(file, "", "not an OctoMap file: the first line must start with \"" + kBinaryHeader +
                                   "\" (.bt) or \"" + kFullHeader + "\" (.ot)");
  bool data = false;
  while (!data && nextLine(line)) {
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword) || keyword[0] == '#') continue;
    if (keyword == "data") {
      data = true;
    } else if (keyword == "id") {
      words >> h.id;
    } else if (keyword == "size") {
      std::string v;
      words >> v;
      char* end = nullptr;
      h.size = std::strtoll(v.c_str(), &end, 10);
      if (v.empty() || *end || h.size < 0 || h.size > 0xffffffffLL)
        throw InputError(file, "size", "must be a node count, got \"" + v + "\"");
    } else if (keyword == "res") {
      std::string v;
      words >> v;
      char* end = nullptr;
      h.res = std::strtod(v.c_str(), &end);
      if (v.empty() || *end || !std::isfinite(h.res) || !(h.res > 0))
        throw InputError(file, "res", "must be a positive resolution in metres, got \"" + v + "\"");
    } else {
      throw InputError(file, keyword, "unknown header keyword");
    }
  }
  if (!data) throw InputError(file, "data", "the header ends before its \"data\" line: truncated file");
  if (h.binary && h.id != "OcTree") throw InputError(file, "id", "must be OcTree, got \"" + h.id + "\"");
  if (!h.binary && h.id != "OcTree" && h.id != "ColorOcTree")
    throw InputError(file, "id", "\"" + h.id + "\" is not a tree pilepick can read: OcTree or ColorOcTree");
  if (h.size < 0) throw InputError(file, "size", "missing");
  if (h.res == 0) throw InputError(file, "res", "missing");
  h.data = pos;
  return h;
}

// .bt, as OccupancyOcTreeBase::readBinaryNode reads it: two bytes per node with children,
// two bits per child (01 occupied, 10 free, 11 has children), depth first.
void walkBinary(const std::string& file, const std::string& bytes, std::size_t& pos, int depth, long long& nodes) {
  if (pos + 2 > bytes.size()) throw InputError(file, "data", "ends inside the tree: truncated file");
  const unsigned bits = static_cast<unsigned char>(bytes[pos]) |
                        static_cast<unsigned>(static_cast<unsigned char>(bytes[pos + 1])) << 8;
  pos += 2;
  for (int i = 0; i < 8; ++i) {
    const unsigned child = (bits >> (2 * i)) & 3u;
    if (child == 0) continue;
    ++nodes;
    if (child == 3) {
      if (depth + 1 >= kTreeDepth)
        throw InputError(file, "data", "a voxel of the finest level has children: corrupt file");
      walkBinary(file, bytes, pos, depth + 1, nodes);
    }
  }
}

// .ot, as OcTreeBaseImpl::readNodesRecurs reads it: each node's value (float log-odds, then
// r g b for a ColorOcTree), then one byte with a bit per existing child, depth first.
void walkFull(const std::string& file, const std::string& bytes, std::size_t payload, std::size_t& pos,
              int depth, long long& nodes) {
  if (pos + payload + 1 > bytes.size()) throw InputError(file, "data", "ends inside the tree: truncated file");
  float value = 0;
  std::memcpy(&value, bytes.data() + pos, sizeof value);
  if (!std::isfinite(value)) throw InputError(file, "data", "a node's log-odds is not finite: corrupt file");
  const unsigned children = static_cast<unsigned char>(bytes[pos + payload]);
  pos += payload + 1;
  if (children != 0 && depth + 1 > kTreeDepth)
    throw InputError(file, "data", "a voxel of the finest level has children: corrupt file");
  for (int i = 0; i < 8; ++i)
    if (children & (1u << i)) {
      ++nodes;
      walkFull(file, bytes, payload, pos, depth + 1, nodes);
    }
}

}  // namespace

std::string readOctreeBytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "", "cannot open file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(file, "", "cannot read file");
  if (bytes.empty()) throw InputError(file, "", "empty file");
  return bytes;
}

OctreeHeader checkOctreeBytes(const std::string& file, const std::string& bytes) {
  const OctreeHeader h = parseHeader(file, bytes);
  std::size_t pos = h.data;
  long long nodes = 0;
  if (h.size > 0) {
    nodes = 1;  // the root
    if (h.binary)
      walkBinary(file, bytes, pos, 0, nodes);
    else
      walkFull(file, bytes, h.id == "ColorOcTree" ? 7 : 4, pos, 0, nodes);
  }
  if (nodes != h.size)
    throw InputError(file, "size", "header says " + std::to_string(h.size) + " nodes, the data holds " +
                                       std::to_string(nodes));
  if (pos != bytes.size())
    throw InputError(file, "data", std::to_string(bytes.size() - pos) + " bytes after the tree: corrupt file");
  return h;
}

}  // namespace pilepick::occupancy_detail
