// PNG masks and images.
#include "fuzz_file.h"
#include "pilepick/viz/png.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pilepick::fuzz::readAsFile(data, size, ".png", [](const std::string& p) { pilepick::readPng(p); });
}
