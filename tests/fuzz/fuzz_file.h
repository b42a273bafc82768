#pragma once
// A reader run on the fuzzer's bytes: pilepick's readers take paths, so the bytes go to a
// file of this process's own first. Bad input must end in an InputError; anything else
// that escapes (another exception, a crash, a sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

#include "pilepick/core/error.h"

namespace pilepick::fuzz {

inline void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

template <class Read>
void expectInputError(Read read) {
  try {
    read();
  } catch (const InputError&) {
  }
}

template <class Read>
int readAsFile(const std::uint8_t* data, std::size_t size, const std::string& extension, Read read) {
  const std::string path = "/tmp/pilepick-fuzz-" + std::to_string(::getpid()) + extension;
  writeBytes(path, std::string(reinterpret_cast<const char*>(data), size));
  expectInputError([&] { read(path); });
  return 0;
}

// A valid file the fuzzer's bytes edit, so that a large or binary file (a model, a cloud)
// is mutated where it matters without a copy of it in the corpus. The first byte chooses:
// 0 the rest replaces the file; 1 the file is cut after the next two bytes' count (modulo
// its size + 1); 2 every three bytes that follow set one byte (two bytes of offset modulo
// the size, then the value); 3 the file is removed.
struct Edit {
  bool remove = false;
  std::string bytes;
};

inline Edit edited(const std::string& original, const std::uint8_t* data, std::size_t size) {
  if (size == 0) return {false, original};
  const std::uint8_t* rest = data + 1;
  const std::size_t n = size - 1;
  switch (data[0] % 4) {
    case 0: return {false, std::string(reinterpret_cast<const char*>(rest), n)};
    case 1: {
      const std::size_t at = n >= 2 ? (std::size_t(rest[0]) << 8 | rest[1]) % (original.size() + 1) : original.size() / 2;
      return {false, original.substr(0, at)};
    }
    case 2: {
      std::string bytes = original;
      for (std::size_t i = 0; i + 3 <= n && !bytes.empty(); i += 3)
        bytes[(std::size_t(rest[i]) << 8 | rest[i + 1]) % bytes.size()] = static_cast<char>(rest[i + 2]);
      return {false, bytes};
    }
    default: return {true, {}};
  }
}

// A folder of valid files made once per process; each input edits one of them (its first
// byte chooses which, the rest is an Edit), the reader runs on the folder, and the file
// gets its bytes back.
class TemplateFolder {
public:
  TemplateFolder(std::filesystem::path root, std::vector<std::string> files) : root_(std::move(root)), files_(std::move(files)) {
    for (const std::string& f : files_) originals_.push_back(readBytes((root_ / f).string()));
  }
  const std::filesystem::path& root() const { return root_; }

  template <class Read>
  int run(const std::uint8_t* data, std::size_t size, Read read) {
    if (size == 0) return 0;
    const std::size_t which = data[0] % files_.size();
    const std::string path = (root_ / files_[which]).string();
    const Edit e = edited(originals_[which], data + 1, size - 1);
    if (e.remove) std::filesystem::remove(path);
    else writeBytes(path, e.bytes);
    expectInputError(read);
    writeBytes(path, originals_[which]);
    return 0;
  }

private:
  std::filesystem::path root_;
  std::vector<std::string> files_;
  std::vector<std::string> originals_;
};

// A folder of this process's own under /tmp, empty.
inline std::filesystem::path freshFolder(const std::string& name) {
  const std::filesystem::path dir = "/tmp/pilepick-fuzz-" + std::to_string(::getpid()) + "-" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace pilepick::fuzz
