#include "pilepick/core/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include <unistd.h>

#include "pilepick/core/error.h"

namespace pilepick {

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.has_parent_path() && (fs::create_directories(path.parent_path(), ec), ec))
    throw InputError(path.parent_path().string(), "", "cannot make the folder (" + ec.message() + ")");
  fs::path tmp = path;
  tmp += ".tmp-" + std::to_string(::getpid());
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      const std::string why = errno ? std::strerror(errno) : "write failed";
      fs::remove(tmp, ec);
      throw InputError(path.string(), "", "cannot write file (" + why + ")");
    }
    out.close();
    if (!out) {
      fs::remove(tmp, ec);
      throw InputError(path.string(), "", "cannot write file (closing it failed)");
    }
  }
  if (fs::rename(tmp, path, ec), ec) {
    const std::string why = ec.message();
    fs::remove(tmp, ec);
    throw InputError(path.string(), "", "cannot write file (" + why + ")");
  }
}

}  // namespace pilepick
