#pragma once
/// \file
/// \brief Grasps tried on the fitted shapes before the robot tries them: what the camera
/// saw of an object is not all of it, and a grasp planned on the seen points alone may close
/// on a neighbour's points or land a finger on a hidden part.
#include <string>
#include <vector>

#include "pilepick/core/action.h"
#include "pilepick/core/gripper.h"
#include "pilepick/decision/shape_fit.h"

namespace pilepick {

class GraspEstimator;
class OccupancyQuery;

/// \brief Checks the feasible `candidates` of segment `segment` on the fitted shapes
/// (checkGrasp with every fitted mesh as an object) and moves those that hold there ahead
/// of those that do not, each group in its old order; each checked candidate says what
/// the check found (`on_fitted_shapes`); a suction candidate whose cup does not seal on the
/// fitted shape becomes infeasible. Nothing changes when the segment has no fit.
/// Throws std::out_of_range when `segment` has no entry in `fits`.
void preferGraspsThatHoldOnFittedShapes(std::vector<GraspCandidate>& candidates, int segment, const ShapeFits& fits,
                                        const GripperModel& gripper);

/// \brief When a fit explains the seen points well enough to plan a grasp on it: all of
/// them within `max_residual` (RMS), or, since a segment that holds a neighbour's points
/// is the case grasps on the shape are for, at least `min_inlier_share` of them lying on
/// the shape (ShapeFit::inlier_share) within `max_residual` among themselves.
struct FitAcceptance {
  double max_residual = 0.004;     ///< m
  double min_inlier_share = 0.75;  ///< above 1: never
};

/// \brief Whether `fit` is good enough by `accept`.
bool fitGoodEnough(const ShapeFit& fit, const FitAcceptance& accept);

/// \brief Why no grasp can be planned on `fit`'s shape, for the evidence: no fit, one that
/// misses the seen points by `accept` (its figures against the needed ones), or one that
/// shows no top from above.
std::string fitRefusal(const ShapeFit& fit, const FitAcceptance& accept);

/// \brief Segment `segment` as its fitted shape shows it from above: the shape's top over
/// its height grid as the seen points, nothing hidden. What a segment holds of its
/// neighbours widens the jaws its own points need; its class's shape does not.
/// Returns false, leaving `out` alone, when the segment has no fit, or one not good enough
/// (fitGoodEnough). Throws std::out_of_range when `segment` has no entry in `fits`.
bool fittedShapeSegment(const Segments& segments, int segment, const ShapeFits& fits, const FitAcceptance& accept,
                        Segment& out);

/// \brief Top-down grasps planned on segment `segment`'s fitted shape (fittedShapeSegment),
/// checked against the occupancy like any other, and those that hold on the fitted shapes
/// first (preferGraspsThatHoldOnFittedShapes). Empty when the segment has no fit good enough.
std::vector<GraspCandidate> graspsOnFittedShape(const GraspEstimator& estimator, const Segments& segments, int segment,
                                                const ShapeFits& fits, const FitAcceptance& accept,
                                                const OccupancyQuery* occupancy);

}  // namespace pilepick
