// Scene files (YAML), read against the project's catalog.
#include "fuzz_file.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const pilepick::Catalog catalog = pilepick::Catalog::load(PILEPICK_SOURCE_DIR "/configs/catalog.yaml");
  return pilepick::fuzz::readAsFile(data, size, ".yaml", [](const std::string& p) { pilepick::loadScene(p, catalog); });
}
