#pragma once
/// \file
/// \brief Where a target nobody sees probably lies, and a sweep line through that place:
/// under the segments big and high enough to cover an object of its size.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pilepick/core/action.h"
#include "pilepick/core/gripper.h"
#include "pilepick/core/occupancy_query.h"
#include "pilepick/core/segments.h"
#include "pilepick/decision/bin_geometry.h"

namespace pilepick {

/// \brief One way the target can rest on a face: its footprint and its height.
struct RestingPose {
  double long_side = 0;   ///< of the footprint
  double short_side = 0;  ///< of the footprint
  double height = 0;      ///< above what it rests on
};

/// \brief The three ways an object with bounding-box `dimensions` (any order, m) can lie
/// on a face, lowest first. Throws std::invalid_argument unless all three are positive.
std::vector<RestingPose> restingPoses(const Eigen::Vector3d& dimensions);

/// \brief Thresholds of the sweep estimate.
struct SweepParams {
  /// \brief A segment can hide the target when this fraction of the target's footprint (per
  /// side) fits in its own: a target mostly under one segment and partly under its neighbours
  /// is still missed by the segmenter.
  double cover_fraction = 0.7;
  double min_thickness = 0.01;       ///< a covering segment is at least this thick (m)
  double wall_margin = 0.02;         ///< kept from the inner walls, beyond half the gripper's footprint
  double height_above_target = 0.01; ///< fingertips this far above the hidden target's top
  double min_height = 0.01;          ///< lowest fingertip height above the floor
  double approach_gap = 0.02;        ///< start this far before the covering segment's footprint
  double min_length = 0.05;          ///< shorter lines are a last resort
  double sweep_past = 0.06;          ///< a sweep ends this far past the covering segment's far side
  double push_length = 0.08;         ///< a push ends this far past the pushed segment's centre
  /// \brief A stuck segment whose footprint comes this close to a wall is dragged off it:
  /// no finger fits between.
  double drag_wall_gap = 0.02;
  double drag_length = 0.04;  ///< a drag's line, from its start on the top
  /// \brief A drag starts this far wallward of the top's centre, so a round object rolling
  /// away under the fingertips stays under them to the line's end.
  double drag_over = 0.01;
  double drag_press = 0.005;  ///< the line this far below the seen top: the guarded way down meets it
};

/// \brief The result: hiding places, the sweep line, and why.
struct SweepEstimate {
  bool found = false;                      ///< a sweep line was made (something may hide the target)
  SweepAction sweep;                       ///< valid when found
  std::vector<HidingPlace> places;         ///< most probable first
  Eigen::Vector3d focus = Eigen::Vector3d::Zero();  ///< where the line aims (world)
  double margin = 0;                       ///< distance the line keeps from the inner walls (m)
  std::vector<std::string> evidence;
};

/// \brief Estimates hiding places and a sweep line inside the bin.
///
/// A segment is a hiding place when, for some resting pose of the target, the target's
/// footprint (times cover_fraction) fits in the segment's full-box footprint and the segment's
/// top rises at least that pose's height + min_thickness above the floor. Its weight is the
/// volume it hides, footprint area x (top - min_thickness): big, high segments hide most.
/// When no segment can hide the target alone, every segment with room under it is a place
/// (the target may lie under several), weighed the same way. The line runs along a bin axis through the most probable place, from approach_gap
/// before it to sweep_past beyond it (at most to the wall margin), the fingertips just above the hidden target's
/// top. The tool is the closed gripper pushing broad side first. Of the four axis directions
/// it prefers, in this order: a start that is not occupied, a start that is not on the
/// covering segment (the wall margin can pull it there), a length of at least min_length, the
/// most probability crossed, the longest line. Lines that repeat one of `futile` (sweeps
/// that moved nothing: a start within 2 cm, the same heading) come after all others.
class SweepEstimator {
public:
  /// \brief `gripper` sizes the sweeping tool (the closed gripper), `bin` bounds the line.
  SweepEstimator(const GripperModel& gripper = {}, const BinGeometry& bin = {}, const SweepParams& params = {});

  /// \brief Hiding places for a target of `target_dimensions`, most probable first.
  std::vector<HidingPlace> hidingPlaces(const Eigen::Vector3d& target_dimensions, const Segments& segments) const;

  /// \brief Places and a sweep line. `occupancy` (may be null) rejects start points inside
  /// occupied or unknown space.
  SweepEstimate estimate(const Eigen::Vector3d& target_dimensions, const Segments& segments,
                         const OccupancyQuery* occupancy, const std::vector<SweepAction>& futile = {}) const;

  /// \brief A push of one seen object that cannot be grasped where it lies: the closed gripper
  /// comes down beside it, fingertips at half its top's height, and moves through its centre
  /// push_length past it, preferring a free start and a heading away from the walls. Throws
  /// std::invalid_argument when `segment` is not one of `segments`.
  SweepEstimate push(int segment, const Segments& segments, const OccupancyQuery* occupancy,
                     const std::vector<SweepAction>& futile = {}) const;
  /// \brief A drag of one seen object against a wall (SweepAction::drag): the closed
  /// fingertips come down on its top, drag_over wallward of the top's centre, and move it
  /// drag_length straight away from the walls within drag_wall_gap of its footprint (two in
  /// a corner: diagonally). Not found when no wall is that close, when the tool cannot reach
  /// the top without meeting a wall, or when the line repeats one of `futile`. Throws
  /// std::invalid_argument when `segment` is not one of `segments`.
  SweepEstimate drag(int segment, const Segments& segments, const std::vector<SweepAction>& futile = {}) const;
  /// \brief Distance the line keeps from the inner walls: wall_margin + half the tool's footprint.
  double wallMargin() const;

private:
  GripperModel gripper_;
  BinGeometry bin_;
  SweepParams params_;
};

}  // namespace pilepick
