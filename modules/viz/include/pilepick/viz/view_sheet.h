#pragma once
/// \file
/// \brief The picture `pilepick view` writes: the views of a scene tiled, each named, over
/// a footer with the legend and the notes (resolution, voxel counts, bounds).
#include <cstdint>
#include <string>
#include <vector>

#include "pilepick/core/image.h"
#include "pilepick/core/view_scene.h"

namespace pilepick {

/// \brief Where the parts of a sheet go.
struct SheetLayout {
  int columns = 1, rows = 1;
  int tile_width = 0, tile_height = 0;  ///< each view's image
  int footer_height = 0;                ///< legend and notes, under the tiles
};

/// \brief The layout of `views` tiles on a `width` x `height` sheet for `scene`'s legend
/// and notes. Throws std::invalid_argument when the tiles would be under 16 x 16 px.
SheetLayout sheetLayout(std::size_t views, const ViewScene& scene, int width, int height);

/// \brief The sheet: `tiles` (RGB, each of the layout's tile size) in rows, captioned with
/// `names`, the scene's title on the first, legend and notes in the footer.
Image<std::uint8_t> composeSheet(const SheetLayout& layout, const std::vector<Image<std::uint8_t>>& tiles,
                                 const std::vector<std::string>& names, const ViewScene& scene);

}  // namespace pilepick
