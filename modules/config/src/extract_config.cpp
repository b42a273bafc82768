#include "pilepick/config/extract_config.h"

#include "pilepick/config/yaml_field.h"

namespace pilepick {

ExtractSettings loadExtractConfig(const std::string& path) {
  const yaml::Field root = yaml::Field::load(path);
  root.requireMapWith({"background", "blur_sigma", "canny", "close_px", "min_area", "max_area", "min_solidity",
                       "colour_tolerance", "shared_colour_share"});
  ExtractSettings s;
  if (root.has("background")) {
    const auto b = backdropNamed(root["background"].asString());
    if (!b) root["background"].fail("must be white, black or green");
    s.backdrop = *b;
  }
  s.blur_sigma = yaml::boundedDouble(root, "blur_sigma", s.blur_sigma, 0, 20);
  if (root.has("canny")) {
    const auto t = root["canny"].asDoubles<2>();
    if (!(t[0] > 0 && t[0] <= t[1] && t[1] <= 1000)) root["canny"].fail("must be [low, high] with 0 < low <= high <= 1000");
    s.canny_low = t[0];
    s.canny_high = t[1];
  }
  s.close_px = static_cast<int>(yaml::boundedInt(root, "close_px", s.close_px, 0, 50));
  s.min_area = yaml::boundedDouble(root, "min_area", s.min_area, 0, 1);
  s.max_area = yaml::boundedDouble(root, "max_area", s.max_area, 0, 1);
  if (s.min_area > s.max_area) root["min_area"].fail("must not exceed max_area");
  s.min_solidity = yaml::boundedDouble(root, "min_solidity", s.min_solidity, 0, 1);
  s.colour_tolerance = yaml::boundedDouble(root, "colour_tolerance", s.colour_tolerance, 0, 442);
  s.shared_colour_share = yaml::boundedDouble(root, "shared_colour_share", s.shared_colour_share, 0, 1);
  return s;
}

}  // namespace pilepick
