#pragma once
/// \file
/// \brief One recorded RGB-D frame from any of the ways sensors and datasets store it —
/// an organized or unorganized PCD cloud, a 16-bit depth image (with colour) and its
/// intrinsics, one image of a BOP folder — as the organized cloud, colour and camera that
/// perception reads.
#include <optional>
#include <string>

#include "pilepick/core/camera.h"
#include "pilepick/core/image.h"
#include "pilepick/fusion/support_plane.h"

namespace pilepick {

/// \brief Where the frame comes from: `cloud`, or `depth` (with `rgb`), or `bop`.
struct RecordedInput {
  std::string cloud;        ///< PCD; unorganized ones need `camera`
  std::string cloud_frame = "camera";  ///< camera | world (an unorganized cloud's points; world needs a pose)
  std::string depth;        ///< 16-bit depth PNG
  std::string rgb;          ///< colour image (optional): of the depth camera, or of `rgb_camera`
  std::string rgb_camera;   ///< the colour camera (YAML with its world pose, as `camera`'s): the colour is registered onto the depth
  std::string camera;       ///< camera YAML or a BOP scene_camera.json
  double depth_scale = 0;   ///< millimetres per depth unit; 0: the camera file's (BOP), else 1
  std::string bop;          ///< a BOP split folder holding scene folders (000000, 000001, ...)
  int scene = -1;           ///< with `bop`: the scene id
  int image = -1;           ///< with `bop`: the image id; with a scene_camera.json: its entry
};

/// \brief The frame as perception reads it.
struct RecordedFrame {
  std::string source;           ///< the file perception names in segments.json
  CameraModel camera;           ///< intrinsics; the world pose given, or estimated from `support`
  Image<float> cloud;           ///< organized, camera frame
  Image<std::uint8_t> rgb;      ///< may be empty
  bool pose_given = false;      ///< the camera file gave the world pose
  std::optional<SupportPlane> support;  ///< the plane the pose was estimated from, when it was
  std::string note;             ///< how the frame was made (projected points, fitted intrinsics)
};

/// \brief Reads and checks the frame. Throws InputError naming the file, the field and the
/// problem: an 8-bit or colour depth image, depth and colour of different sizes without a
/// colour camera, cameras without the poses registering needs, a camera
/// file with fx <= 0 or without intrinsics, a BOP folder without the scene or image, an
/// unorganized cloud without a camera, a cloud without a finite point.
RecordedFrame readRecordedFrame(const RecordedInput& in);

}  // namespace pilepick
