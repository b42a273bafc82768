#pragma once
// Internal to the occupancy module: OctoMap's two file formats checked before OctoMap reads
// them. OctoMap's readers trust their input: a truncated or corrupt data section makes them
// read garbage child bits and recurse without a depth limit, so the header and the node
// structure are walked here first and only a well-formed file reaches the library.
#include <cstddef>
#include <string>

namespace pilepick::occupancy_detail {

/// OctoMap's tree depth: 16 levels of keys below the root.
constexpr int kTreeDepth = 16;

/// The header of a checked file and where its nodes start.
struct OctreeHeader {
  bool binary = false;  // .bt ("# Octomap OcTree binary file"), else .ot ("# Octomap OcTree file")
  std::string id;       // OcTree, ColorOcTree, ...
  long long size = -1;  // node count
  double res = 0;
  std::size_t data = 0;  // offset of the first node byte
};

/// Reads the header of either format and walks the node structure. A .bt must hold an
/// OcTree; a .ot an OcTree or a ColorOcTree, the node types whose bytes are known here.
/// Throws InputError(file, field, problem) on anything malformed.
OctreeHeader checkOctreeBytes(const std::string& file, const std::string& bytes);

/// The whole file, or InputError when it is missing, unreadable or empty.
std::string readOctreeBytes(const std::string& file);

}  // namespace pilepick::occupancy_detail
