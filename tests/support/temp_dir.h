#pragma once
// A fresh folder per test, removed afterwards, and a one-line file writer.
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace pilepick::testing {

class TempDir {
public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("pilepick-test-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::string write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

private:
  std::filesystem::path path_;
};

inline std::string sourcePath(const std::string& relative) { return std::string(PILEPICK_SOURCE_DIR) + "/" + relative; }

}  // namespace pilepick::testing
