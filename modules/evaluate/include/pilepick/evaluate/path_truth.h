#pragma once
/// \file
/// \brief Whether a planned path is safe on the simulator's true shapes: planning sees
/// only the perceived occupancy, so a path is swept once more against the true meshes.
#include <string>
#include <vector>

#include "pilepick/core/gripper.h"
#include "pilepick/core/mesh.h"
#include "pilepick/core/path.h"

namespace pilepick {

/// \brief What a path touches on the true shapes.
struct PathTruth {
  bool touches = false;          ///< something it must not touch was touched
  int object = -1;               ///< the first object touched that must not be (-1: none or a fixture)
  bool fixture = false;          ///< a wall, the floor or the table was touched
  int waypoint = -1;             ///< on the way to this waypoint
  std::string what;              ///< "object 3 on the way to waypoint 2 (free)", empty when clean
};

/// \brief Sweeps the gripper's boxes (palm and fingers at each waypoint's opening) along
/// `path` in steps of at most 2 mm and 1 degree and looks for surface samples (about
/// `spacing` apart) of the true meshes inside them; the fixtures (walls, floor, table) are
/// boxes in the simulator too and are tested as boxes. For a grasp every object but
/// `grasped` counts, and the fixtures; for a sweep only the fixtures (objects are there to
/// be pushed), and objects on its free motion from home. On the transfer the grasped
/// object's true surface, carried rigidly with the tool, must stay out of the fixtures.
PathTruth checkPathOnTruth(const Path& path, const GripperModel& gripper, int grasped,
                           const std::vector<TriangleMesh>& objects, const std::vector<OrientedBox>& fixtures,
                           double spacing = 0.0025);

}  // namespace pilepick
