// Reading .bt files. OctoMap's reader trusts its input: a truncated or corrupt data
// section makes it read garbage child bits and recurse without a depth limit. So the
// header and the node structure are checked here first, and only a well-formed file is
// handed to octomap::OcTree::readBinary.
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <octomap/OcTree.h>

#include "pilepick/core/error.h"
#include "voxel_grid.h"

namespace pilepick::occupancy_detail {
namespace {

constexpr int kTreeDepth = 16;
const std::string kHeader = "# Octomap OcTree binary file";

struct Header {
  std::string id;
  long long size = -1;
  double res = 0;
  std::size_t data = 0;  // offset of the first node byte
};

Header parseHeader(const std::string& file, const std::string& bytes) {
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
  if (line.compare(0, kHeader.size(), kHeader) != 0)
    throw InputError(file, "", "not an OctoMap binary tree: the first line must start with \"" + kHeader + "\"");
  Header h;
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
  if (h.id != "OcTree") throw InputError(file, "id", "must be OcTree, got \"" + h.id + "\"");
  if (h.size < 0) throw InputError(file, "size", "missing");
  if (h.res == 0) throw InputError(file, "res", "missing");
  h.data = pos;
  return h;
}

// Walks the node structure as OccupancyOcTreeBase::readBinaryNode reads it: two bytes per
// node with children, two bits per child (01 occupied, 10 free, 11 has children), depth first.
void walk(const std::string& file, const std::string& bytes, std::size_t& pos, int depth, long long& nodes) {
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
      walk(file, bytes, pos, depth + 1, nodes);
    }
  }
}

}  // namespace

VoxelGrid readBtFile(const std::filesystem::path& path, const Bounds3& bounds) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file, "", "cannot open file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(file, "", "cannot read file");
  if (bytes.empty()) throw InputError(file, "", "empty file");

  const Header h = parseHeader(file, bytes);
  std::size_t pos = h.data;
  long long nodes = 0;
  if (h.size > 0) {
    nodes = 1;  // the root
    walk(file, bytes, pos, 0, nodes);
  }
  if (nodes != h.size)
    throw InputError(file, "size", "header says " + std::to_string(h.size) + " nodes, the data holds " +
                                       std::to_string(nodes));
  if (pos != bytes.size())
    throw InputError(file, "data", std::to_string(bytes.size() - pos) + " bytes after the tree: corrupt file");

  // The bounds are the caller's; only a resolution too fine for them is the file's fault.
  if (!bounds.min.allFinite() || !bounds.max.allFinite() || (bounds.min.array() > bounds.max.array()).any())
    throw std::invalid_argument("occupancy: bounds must be finite with min <= max");
  try {
    voxelCount(bounds, h.res);
  } catch (const std::invalid_argument& e) {
    throw InputError(file, "res", std::to_string(h.res) + " does not fit the bounds: " + e.what());
  }

  // The data section alone: the header is parsed already, and the library's readBinary
  // would print its debug output.
  octomap::OcTree tree(h.res);
  std::istringstream stream(bytes, std::ios::binary);
  stream.seekg(static_cast<std::streamoff>(h.data));
  if (h.size > 0) tree.readBinaryData(stream);
  if (!stream || static_cast<long long>(tree.size()) != h.size)
    throw InputError(file, "data", "OctoMap cannot read the tree");
  VoxelGrid g = VoxelGrid::over(bounds, h.res);
  fillFromOcTree(tree, g);
  return g;
}

}  // namespace pilepick::occupancy_detail
