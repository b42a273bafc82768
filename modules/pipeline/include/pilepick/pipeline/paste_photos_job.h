#pragma once
/// \file
/// \brief `pilepick paste photos`: inputs for `paste extract` and `paste generate` made by
/// pilepick itself, so that the 2D tool runs end to end with nothing downloaded: "photos"
/// of the catalog's objects, each alone on a plain background, rendered by the synthetic
/// camera from several viewpoints (PHOTOS/CLASS/view_NN.png), and procedural background
/// textures (BACKGROUNDS/texture_NN.png).
#include <cstdint>
#include <string>
#include <vector>

#include "pilepick/core/extract_settings.h"

namespace pilepick {

class Catalog;

struct PastePhotosJob {
  std::string out;                   ///< photos/ and backgrounds/ are made in it
  std::vector<std::string> classes;  ///< empty: every class of the catalog
  int views = 10;                    ///< photos per class
  int width = 480, height = 360;     ///< of a photo
  Backdrop backdrop = Backdrop::White;
  int backgrounds = 21;              ///< textures, as many as the thesis's backgrounds
  int background_width = 800, background_height = 600;
  std::uint64_t seed = 1;
  int threads = 0;
};

/// \brief Throws InputError on an unknown class or counts and sizes out of range.
void runPastePhotos(const PastePhotosJob& job, const Catalog& catalog);

}  // namespace pilepick
