#pragma once
/// \file
/// \brief PNG encoding and decoding of images and masks (8-bit and 16-bit).
#include <cstdint>
#include <string>

#include "pilepick/core/image.h"

namespace pilepick {

/// \brief PNG bytes of an 8-bit image with 1 (grey) or 3 (RGB) channels.
std::string encodePng(const Image<std::uint8_t>& image);

/// \brief PNG bytes of a 16-bit single-channel image (depth in mm, instance maps).
std::string encodePng16(const Image<std::uint16_t>& image);

/// \brief A PNG file as 8-bit (1 or 3 channels, RGB order). Throws InputError.
Image<std::uint8_t> readPng(const std::string& path);

/// \brief A 16-bit single-channel PNG file. Throws InputError.
Image<std::uint16_t> readPng16(const std::string& path);

}  // namespace pilepick
