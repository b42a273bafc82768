#pragma once
/// \file
/// \brief Reading a whole file, with the one error line every reader gives when it cannot.
#include <string>

namespace pilepick {

/// \brief The bytes of `path`. Throws InputError "path: cannot open file (reason)" when it
/// cannot be opened.
std::string readWholeFile(const std::string& path);

}  // namespace pilepick
