// Object catalogs (YAML); a `mesh:` they name is looked for beside the input.
#include "fuzz_file.h"
#include "pilepick/scene/catalog.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pilepick::fuzz::readAsFile(data, size, ".yaml", [](const std::string& p) { pilepick::Catalog::load(p); });
}
