#pragma once
/// \file
/// \brief Reading a COCO-amodal dataset back: images, depth and ground-truth masks.
#include <cstdint>
#include <string>
#include <vector>

#include "pilepick/core/image.h"
#include "pilepick/core/rle.h"

namespace pilepick {

/// \brief A ground-truth object of a COCO-amodal file.
struct GtObject {
  long id = 0;
  int class_id = 0;
  Rle full, visible;
  bool ignore = false;
};

/// \brief One image of a COCO-amodal file and its objects.
struct GtImage {
  long id = 0;
  std::string file_name;        ///< relative to the dataset root
  std::string depth_file_name;  ///< may be empty
  int width = 0, height = 0;
  double depth_scale = 0.1;     ///< depth PNG value x depth_scale = millimetres
  std::vector<GtObject> objects;
};

/// \brief The images and annotations of a COCO-amodal file (no pixels read). Throws
/// InputError naming the file and the field.
std::vector<GtImage> readCocoAmodal(const std::string& path);

/// \brief The RGB image of `image`, found relative to `root`. Throws InputError.
Image<std::uint8_t> loadRgb(const GtImage& image, const std::string& root);

/// \brief Depth in metres (NaN where 0 = no return), or an empty image when the file
/// names none. Throws InputError.
Image<float> loadDepth(const GtImage& image, const std::string& root);

}  // namespace pilepick
