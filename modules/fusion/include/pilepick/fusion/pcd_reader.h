#pragma once
/// \file
/// \brief Reading recorded point clouds (PCD, any of ascii / binary / binary_compressed)
/// into the plain arrays every stage uses.
#include <filesystem>

#include <vector>

#include "pilepick/core/image.h"
#include "pilepick/core/pcd_writer.h"

namespace pilepick {

/// \brief A cloud as read: organized when `cloud.height > 1`.
struct RecordedCloud {
  Image<float> cloud;        ///< 3 channels x y z, NaN where there is no return
  Image<std::uint8_t> rgb;   ///< 3 channels, empty when the file has no colour
  std::size_t finite_points = 0;
};

/// \brief Reads `path`. Throws InputError(file, field, problem) for a missing, truncated or
/// malformed file, one without x y z, or one of more than 8192 x 8192 points.
RecordedCloud readPcd(const std::filesystem::path& path);

/// \brief Reads a labelled cloud as encodeLabelledPcd writes it (fields x y z rgb label
/// normal_x normal_y normal_z; rgb and normals optional). Throws InputError like readPcd,
/// and when the file has no label field.
std::vector<LabelledPoint> readLabelledPcd(const std::filesystem::path& path);

}  // namespace pilepick
