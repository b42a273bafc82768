#pragma once
/// \file
/// \brief Writing files so that an interrupted run never leaves a half-written one.
#include <filesystem>
#include <string_view>

namespace pilepick {

/// \brief Writes `bytes` to `path` through a temporary sibling and a rename, creating
/// parent folders. Throws std::runtime_error naming the path when writing fails.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace pilepick
