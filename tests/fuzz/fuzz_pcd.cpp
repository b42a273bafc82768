// PCD clouds, ASCII and binary, through PCL's reader and ours.
#include "fuzz_file.h"
#include "pilepick/fusion/pcd_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pilepick::fuzz::readAsFile(data, size, ".pcd", [](const std::string& p) { pilepick::readPcd(p); });
}
