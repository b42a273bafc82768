#include "pilepick/pipeline/data_folder.h"

#include <cstdlib>
#include <filesystem>

namespace pilepick {

std::string dataFolder() {
  const char* dir = std::getenv("PILEPICK_DATA_DIR");
  return dir && *dir ? dir : PILEPICK_DATA_DIR;
}

std::string dataFile(const std::string& path) {
  return std::filesystem::path(path).is_absolute() ? path : dataFolder() + "/" + path;
}

}  // namespace pilepick
