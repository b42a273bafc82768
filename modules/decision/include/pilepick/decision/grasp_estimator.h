#pragma once
/// \file
/// \brief Grasps for one segment from its visible points: top-down parallel-jaw grasps that
/// close across the narrow side of the points' footprint, near the top; the same leaned to a
/// side when none of them is free; and, when the hand has a suction cup, the cup along the
/// normal of every face patch flat enough to seal.
/// Every finger, the palm, the cup and the approach column are checked against the occupancy.
#include <string>
#include <vector>

#include "pilepick/core/action.h"
#include "pilepick/core/gripper.h"
#include "pilepick/core/occupancy_query.h"
#include "pilepick/core/segments.h"
#include "pilepick/decision/bin_geometry.h"

namespace pilepick {

/// \brief How candidates are made and scored.
struct GraspParams {
  double opening_margin = 0.010;   ///< added to the measured width: 5 mm of slack per finger
  /// \brief The least slack per pair of fingers: an object wider than the gripper's opening
  /// less the full margin, but not less this, is taken with the jaws wide open.
  double min_opening_margin = 0.004;
  /// \brief Wider openings tried first, beyond width + margin, when the fingers still find
  /// free space there (up to the gripper's limit): what is seen of an object is often
  /// narrower than the object, and a wider approach forgives it.
  std::vector<double> extra_openings = {0.020, 0.010};
  double grasp_depth = 0.025;      ///< fingertips this far below the local top, at most
  double min_depth = 0.005;        ///< less than this to pinch: the object is too flat
  double palm_gap = 0.010;         ///< the palm stays this far above the top (depth <= finger - gap)
  double floor_gap = 0.003;        ///< fingertips stay this far above the object's support
  /// \brief Closing-axis turns tried from the narrow PCA axis (rad): the narrow side first,
  /// then alternatives for when a neighbour blocks it.
  std::vector<double> angles = {0, 0.5236, -0.5236, 1.0472, -1.0472, 1.5708};
  /// \brief The highest point becomes a grasp position of its own when it stands this far
  /// above the points' mean height: a tilted object is best held near its top.
  double top_rise = 0.01;
  int min_points = 10;             ///< visible points needed for any grasp
  int min_strip_points = 5;        ///< points between the jaws needed to measure the width
  /// \brief Above this hidden fraction the visible points may be narrower than the object,
  /// so the width also counts the full box's footprint between the jaws.
  double hidden_width_fraction = 0.25;
  std::vector<double> clearance_steps = {0.005, 0.010};  ///< finger growths tested for room (m)
  double w_width = 0.25;           ///< weight of the width margin term
  double w_alignment = 0.30;       ///< weight of the alignment term
  double w_clearance = 0.20;       ///< weight of the clearance term
  double w_centrality = 0.25;      ///< weight of the centroid-closeness term
  /// \brief Leans tried, each way about the finger-width axis and about the closing axis, as
  /// shares of the gripper's `jaws_max_tilt`, when no top-down grasp of the jaws is free.
  std::vector<double> tilts = {0.5, 1.0};
  int tilted_max = 6;              ///< tilted candidates kept per segment (and as many rejected)
  /// \brief A leaned finger's seen contact must face it within this angle (rad), or the jaws
  /// slip off: the friction cone of a finger pad on a box's or can's surface.
  double tilted_contact_cone = 0.52;
  double tilted_contact_band = 0.003;  ///< seen points this near a finger's side of the width are its contact (m)
  int suction_min_points = 20;     ///< seen points within a cup's radius needed to try a patch
  int suction_max = 6;             ///< suction candidates kept per segment (and as many rejected)
};

/// \brief Makes, checks and ranks the grasp candidates of a segment.
///
/// Positions: the footprint's mean, two points a quarter of its length either way along the
/// long axis, and the highest point when it stands out. At each position and angle the width
/// is measured on the points in the strip the fingers span, above the fingertips (and on the
/// full box's footprint when much is hidden). A candidate is rejected (with
/// the reason, "kind: details") for too few points, too flat, too wide for the gripper, a bin
/// collision, or an occupied-or-unknown finger, palm or approach column (the object's own
/// voxels ignored). Feasible ones are scored by width margin, alignment, clearance and
/// centrality, each 0..1.
///
/// When no top-down jaw grasp is free and the segment is not mostly hidden (its seen points
/// then say how wide it is across a leaned axis), the ones that met the bin or the pile are
/// leaned by `tilts` and checked again (tiltedCandidates): a can against a wall is taken with
/// the palm leaning away from it, the finger on the wall's side coming in high.
///
/// With a suction cup (GripperModel::suction), suction candidates follow (suctionCandidates):
/// feasible jaws first, then feasible suction, then the rejected of both, so the cup takes
/// what the jaws cannot.
class GraspEstimator {
public:
  /// \brief Uses `gripper` for geometry and `bin` for the floor and walls.
  explicit GraspEstimator(const GripperModel& gripper = {}, const BinGeometry& bin = {},
                          const GraspParams& params = {});

  /// \brief All candidates for `segment` (index `index` in its Segments, the id the occupancy
  /// knows it by): feasible first, best score first, then rejected ones. `occupancy` may be
  /// null: collisions with the pile are then not checked and clearance counts as full.
  std::vector<GraspCandidate> estimate(const Segment& segment, int index, const OccupancyQuery* occupancy) const;

  /// \brief The gripper in use.
  const GripperModel& gripper() const { return gripper_; }
  /// \brief The parameters in use.
  const GraspParams& params() const { return params_; }

private:
  GripperModel gripper_;
  BinGeometry bin_;
  GraspParams params_;
};

/// \brief The weighted mean of a candidate's four terms (width margin, alignment, clearance,
/// centrality) with the weights of `params`; 0 when they are all 0.
double graspScore(const GraspCandidate& c, const GraspParams& params);

/// \brief The first feasible candidate, or null. It points into `candidates`.
const GraspCandidate* bestGrasp(const std::vector<GraspCandidate>& candidates);
/// \brief Not of a temporary: the pointer would dangle.
const GraspCandidate* bestGrasp(std::vector<GraspCandidate>&&) = delete;

/// \brief One line on why no candidate is feasible: counts per rejection kind and the first
/// candidate's details, e.g. "24 candidates rejected: too wide for the gripper (24); first: ...".
std::string rejectionSummary(const std::vector<GraspCandidate>& candidates);

/// \brief How far a grasp's approach (its tool z) leans from straight down, radians: 0 for a
/// top-down grasp.
double leanFromDown(const GraspCandidate& c);

}  // namespace pilepick
