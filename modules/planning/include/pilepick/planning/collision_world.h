#pragma once
/// \file
/// \brief The planner's collision checker: the robot's boxes, padded, against an FCL octree
/// of the pile's obstacles and the fixtures (Pan et al., "FCL: A general purpose library for
/// collision and proximity queries", ICRA 2012).
#include <memory>
#include <string>
#include <vector>

#include "pilepick/core/oriented_box.h"
#include "pilepick/planning/planning_scene.h"

namespace pilepick {

/// \brief Which obstacles a motion must keep clear of.
enum class Obstacles {
  All,           ///< the whole pile (occupied and unknown voxels) and the fixtures
  AllButTarget,  ///< the same without the grasped segment's voxels: the last approach, the lift, the transfer
  FixturesOnly   ///< walls, floor and table alone: a sweep may push objects
};

/// \brief Collision queries of padded boxes against a planning scene.
///
/// The occupancy becomes two FCL octrees (all obstacles, and all but the target's voxels),
/// so that which voxels count is a choice of tree, not a filter run per query.
class CollisionWorld {
public:
  /// \param target the segment whose voxels AllButTarget leaves out; -1: none.
  CollisionWorld(const PlanningScene& scene, int target);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// \brief True when any of `boxes`, grown by `padding` (m) on every side, touches the
  /// obstacles of `which`. The map's voxels count as whole cubes (FCL's octree), or with
  /// `voxel_centres` only when their centres lie in a box: the rule grasp estimation
  /// judged the grasp by, which contact motions keep (cubes overstate a 5 mm voxel by up to
  /// 2.5 mm a side, more than the fingers' slack).
  bool collides(const std::vector<OrientedBox>& boxes, Obstacles which, double padding,
                bool voxel_centres = false) const;

  /// \brief What `boxes` touch, for people: fixture names, then "segment N class" for the
  /// map's labelled voxels (from the scene's occupancy) or "the unseen pile"; empty when clear.
  std::vector<std::string> contacts(const std::vector<OrientedBox>& boxes, Obstacles which, double padding) const;

  /// \brief The segments other than the target whose voxels (occupied, or unknown and hidden
  /// by them) have centres in `box` grown by `padding`, ascending: what a lifted object meets
  /// as it rises. Unlabelled voxels (the bin's own surfaces) do not count: an object rises
  /// along the walls it lies against.
  std::vector<int> objectsIn(const OrientedBox& box, double padding) const;

  /// \brief Highest point of the pile's obstacles (the top of the highest occupied or unknown
  /// voxel), world z; -inf when there is none.
  double obstacleTop() const;

  /// \brief Number of collides() calls so far (each tests all its boxes).
  long checks() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pilepick
