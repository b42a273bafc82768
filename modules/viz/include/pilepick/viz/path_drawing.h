#pragma once
/// \file
/// \brief A planned path for people: drawn over the camera image (plan.png) and as a
/// coloured mesh (path.ply, which MeshLab, Open3D and CloudCompare open).
#include <cstdint>
#include <string>

#include "pilepick/core/camera.h"
#include "pilepick/core/gripper.h"
#include "pilepick/core/image.h"
#include "pilepick/core/path.h"
#include "pilepick/core/view_scene.h"

namespace pilepick {

/// \brief The path over `rgb` (8-bit, 3 channels): the tool centre's track coloured by
/// waypoint kind (free cyan, approach yellow, lift green, transfer magenta, sweep orange),
/// the fingers and palm outlined at every waypoint but the start, the held object at the
/// lift and a one-line headline (what, found or why not, waypoints, planning time).
Image<std::uint8_t> drawPath(const Image<std::uint8_t>& rgb, const CameraModel& camera, const GripperModel& gripper,
                             const Path& path);

/// \brief The path as a view layer named "path": the gripper's boxes (and the held
/// object's) at every waypoint, coloured as in drawPath, and a 4 mm tube along the track.
ViewLayer pathLayer(const Path& path, const GripperModel& gripper);

/// \brief ASCII PLY, metres, world frame, vertex colours as in drawPath: a 4 mm tube
/// along the track and the gripper's boxes (and the held object's) at every waypoint.
std::string encodePathPly(const Path& path, const GripperModel& gripper);

}  // namespace pilepick
