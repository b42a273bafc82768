#pragma once
/// \file
/// \brief What a motion is planned against: the perceived pile's occupancy, the fixed
/// fixtures around it (bin walls, floor, table) and the segments a grasp may pick up.
#include <limits>
#include <string>
#include <vector>

#include "pilepick/core/oriented_box.h"
#include "pilepick/core/segments.h"
#include "pilepick/occupancy/occupancy_map.h"
#include "pilepick/scene/scene.h"

namespace pilepick {

/// \brief A solid the robot must never touch, not even while sweeping.
struct Fixture {
  std::string name;  ///< for reasons: "bin wall +x", "bin floor", "table"
  OrientedBox box;   ///< world frame
};

/// \brief The world of one planning query. Pointers are borrowed and must outlive it.
struct PlanningScene {
  const OccupancyMap* occupancy = nullptr;  ///< occupied and unknown voxels are obstacles; null: none
  const Segments* segments = nullptr;       ///< what the map's labels name
  /// [i]: the box segment i is carried as once grasped, world frame (a fitted class shape's
  /// box is much tighter than a segment's full box, which reaches down to its support);
  /// missing or empty: the segment's full box.
  std::vector<OrientedBox> carried;
  std::vector<Fixture> fixtures;
  /// The top of the bin's walls (world z; infinite without a bin). A lifted object clears it;
  /// above it unknown voxels no segment hides count as free, as they are only the space
  /// outside the camera's image (OccupancyMap::blockedBelow).
  double wall_top = std::numeric_limits<double>::infinity();
};

/// \brief The bin's floor, its four walls and the table under it, as fixtures.
std::vector<Fixture> binFixtures(const Bin& bin);

/// \brief The height of the bin's wall tops (world z): PlanningScene::wall_top.
double wallTop(const Bin& bin);

}  // namespace pilepick
