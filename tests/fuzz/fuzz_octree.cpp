// OctoMap files (.bt binary trees).
#include "fuzz_file.h"
#include "pilepick/occupancy/octree_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pilepick::fuzz::readAsFile(data, size, ".bt", [](const std::string& p) { pilepick::readOctreeFile(p, true); });
}
