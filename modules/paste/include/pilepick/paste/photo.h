#pragma once
/// \file
/// \brief Photos as people take them: PNG or JPEG files, read into RGB images.
#include <cstdint>
#include <string>

#include "pilepick/core/image.h"

namespace pilepick {

/// \brief Whether `path` names a photo pilepick reads (.png, .jpg, .jpeg, any case).
bool isPhotoFile(const std::string& path);

/// \brief A PNG or JPEG file as an 8-bit RGB image (grey photos made RGB). Throws
/// InputError naming the file when it is not a readable image, or is larger than 16384
/// pixels a side.
Image<std::uint8_t> readPhoto(const std::string& path);

}  // namespace pilepick
