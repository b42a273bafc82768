#pragma once
/// \file
/// \brief One synthesized image of the cut-and-paste generator (the thesis's 2D tool; Dwibedi
/// et al., "Cut, Paste and Learn", 2017): object cut-outs pasted one over the other on a
/// background, each with its full mask (the whole cut-out as pasted) and, once every paste
/// is down, its visible mask; a depth map from the paste order.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pilepick/core/image.h"
#include "pilepick/core/mask.h"

namespace pilepick {

class Rng;

/// \brief An object cut out of a photo.
struct CutOut {
  std::string class_name;
  int class_id = 0;
  std::string source;        ///< the photo it came from, for the records
  Image<std::uint8_t> rgb;   ///< cropped to the mask's box
  Mask mask;                 ///< the same size
  double height = 0.04;      ///< metres it stands above what it lies on, for the depth map
};

/// \brief How a paste's edge meets the background.
enum class Blend { None, Gaussian, Poisson, Mixed };
std::optional<Blend> blendNamed(const std::string& name);  ///< none, gaussian, poisson, mixed
const char* toString(Blend b);

struct PasteSettings {
  int width = 640, height = 480;  ///< of every image
  int per_image = 8;              ///< pastes per image
  double min_size = 0.2, max_size = 0.5;  ///< a paste's longer side, of the image's shorter side
  Blend blend = Blend::Mixed;     ///< Mixed: each paste draws none, Gaussian or Poisson
  bool colour_jitter = true;      ///< brightness and contrast per paste
  double table_distance = 0.6;    ///< metres from the camera to the background
};

struct PastedObject {
  std::string class_name;
  int class_id = 0;
  std::string source;
  Mask full;     ///< the whole paste, clipped to the image
  Blend blend = Blend::None;  ///< as done (Poisson falls back to Gaussian at the image's border)
  double u = 0, v = 0;        ///< where the cut-out's centre went, pixels
  double angle_deg = 0;       ///< its turn, counter-clockwise in the image
  bool flipped = false;       ///< mirrored left to right before the turn
  double top = 0;             ///< metres its top stands above the background
};

struct PastedImage {
  Image<std::uint8_t> rgb;
  Image<float> depth;            ///< metres: the table less the pile's height at each pixel
  Image<std::uint16_t> visible;  ///< paste index + 1 of the topmost paste, 0 = background
  std::vector<PastedObject> objects;  ///< in paste order: each later one lies on top
};

/// \brief One image: `settings.per_image` cut-outs drawn class first (each class as
/// likely), scaled, rotated, flipped and placed at random on a random crop of a random
/// background. Backgrounds must be at least the image's size. Same `rng` state, same bytes.
PastedImage composeImage(const std::vector<CutOut>& cutouts, const std::vector<Image<std::uint8_t>>& backgrounds,
                         const PasteSettings& settings, Rng& rng);

}  // namespace pilepick
