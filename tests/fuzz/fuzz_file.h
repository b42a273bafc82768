#pragma once
// A reader run on the fuzzer's bytes: pilepick's readers take paths, so the bytes go to a
// file of this process's own first. Bad input must end in an InputError; anything else
// that escapes (another exception, a crash, a sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include <unistd.h>

#include "pilepick/core/error.h"

namespace pilepick::fuzz {

template <class Read>
int readAsFile(const std::uint8_t* data, std::size_t size, const std::string& extension, Read read) {
  const std::string path = "/tmp/pilepick-fuzz-" + std::to_string(::getpid()) + extension;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    read(path);
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace pilepick::fuzz
