// Mesh files: the first byte chooses the reader (OBJ, PLY, STL), the rest is the file.
#include "fuzz_file.h"
#include "pilepick/scene/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".obj", ".ply", ".stl"};
  return pilepick::fuzz::readAsFile(data + 1, size - 1, kExtensions[data[0] % 3],
                                    [](const std::string& p) { pilepick::readMesh(p); });
}
