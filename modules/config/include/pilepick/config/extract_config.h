#pragma once
/// \file
/// \brief `paste extract`'s settings from configs/paste/extract.yaml, validated.
#include <string>

#include "pilepick/core/extract_settings.h"

namespace pilepick {

/// \brief Reads an extraction file: `background` (white, black or green), `blur_sigma`,
/// `canny: [low, high]`, `close_px`, `min_area` and `max_area` (shares of the photo),
/// `min_solidity` (the mask's area over its convex hull's),
/// `colour_tolerance` (RGB distance), `shared_colour_share`; a missing key keeps the
/// default. Throws InputError ("file: field: problem") on unknown keys and values out of
/// range.
ExtractSettings loadExtractConfig(const std::string& path);

}  // namespace pilepick
