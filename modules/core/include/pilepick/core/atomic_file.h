#pragma once
/// \file
/// \brief Writing files so that an interrupted run never leaves a half-written one.
#include <filesystem>
#include <string_view>

namespace pilepick {

/// \brief Writes `bytes` to `path` through a temporary sibling and a rename, creating
/// parent folders. Throws InputError naming the path and the system's reason (a full disk, a
/// read-only folder) when writing fails; the temporary is removed.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace pilepick
