#include "pilepick/core/read_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pilepick/core/error.h"

namespace pilepick {

std::string readWholeFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a folder, not a file");
  // Whatever is read whole is a text a person or a tool wrote: a larger one is a mistake,
  // and reading it would take the memory first.
  constexpr std::uintmax_t kMaxBytes = 1ull << 30;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxBytes)
    throw InputError(path, "", "is " + std::to_string(bytes) + " bytes, more than the 1 GiB a text input may hold");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", std::string("cannot open file (") + std::strerror(errno) + ")");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace pilepick
