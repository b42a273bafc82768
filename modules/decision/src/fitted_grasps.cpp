#include "pilepick/decision/fitted_grasps.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "pilepick/core/grasp_check.h"
#include "pilepick/decision/grasp_estimator.h"

namespace pilepick {

void preferGraspsThatHoldOnFittedShapes(std::vector<GraspCandidate>& candidates, int segment, const ShapeFits& fits,
                                        const GripperModel& gripper) {
  if (segment < 0 || segment >= static_cast<int>(fits.fits.size()))
    throw std::out_of_range("preferGraspsThatHoldOnFittedShapes: segment " + std::to_string(segment) + " has no fit");
  if (!fits.fits[segment].fitted) return;
  // Segments without a fit take part as empty meshes: nothing of them can be hit.
  std::vector<TriangleMesh> shapes;
  shapes.reserve(fits.fits.size());
  for (const ShapeFit& f : fits.fits) shapes.push_back(f.mesh);
  for (GraspCandidate& c : candidates) {
    if (!c.feasible) continue;
    const GraspCheck check = checkGrasp(c, gripper, segment, shapes, {});
    c.on_fitted_shapes = check.valid() ? "holds" : check.reason;
    // The cup is the fallback tool and its seal hangs on the surface's curvature, which the
    // seen points show less surely than the class's shape does: a seal the shape refuses is
    // not tried.
    if (c.tool == Tool::Suction && !check.closes) {
      c.feasible = false;
      c.score = 0;
      c.rejection = "no seal on the fitted shape: " + check.reason;
    }
  }
  // Only feasible candidates can hold; the rest keep their order behind them.
  std::stable_partition(candidates.begin(), candidates.end(),
                        [](const GraspCandidate& c) { return c.on_fitted_shapes == "holds"; });
}

bool fitGoodEnough(const ShapeFit& fit, const FitAcceptance& accept) {
  if (!fit.fitted) return false;
  if (fit.residual <= accept.max_residual) return true;
  return fit.inlier_share >= accept.min_inlier_share && fit.inlier_residual <= accept.max_residual;
}

std::string fitRefusal(const ShapeFit& fit, const FitAcceptance& accept) {
  if (!fit.fitted) return "it has none";
  if (fitGoodEnough(fit, accept)) return "its shape shows no top from above";
  char line[200];
  std::snprintf(line, sizeof line,
                "the fit misses its seen points (RMS %.1f mm, %.0f %% of them on the shape at %.1f mm; it needs %.1f mm, "
                "or %.0f %% at %.1f mm)",
                fit.residual * 1000, fit.inlier_share * 100, fit.inlier_residual * 1000, accept.max_residual * 1000,
                accept.min_inlier_share * 100, accept.max_residual * 1000);
  return line;
}

bool fittedShapeSegment(const Segments& segments, int segment, const ShapeFits& fits, const FitAcceptance& accept,
                        Segment& out) {
  if (segment < 0 || segment >= static_cast<int>(fits.fits.size()) || segment >= static_cast<int>(segments.size()))
    throw std::out_of_range("fittedShapeSegment: segment " + std::to_string(segment) + " has no fit");
  const ShapeFit& fit = fits.fits[segment];
  if (!fitGoodEnough(fit, accept) || segment >= static_cast<int>(fits.heights.size())) return false;
  const ShapeHeights& h = fits.heights[segment];
  if (h.empty()) return false;
  Segment s = segments[segment];
  s.points.clear();
  s.normals.clear();
  for (int y = 0; y < h.ny; ++y)
    for (int x = 0; x < h.nx; ++x) {
      const float top = h.top[static_cast<std::size_t>(y) * h.nx + x];
      if (!std::isfinite(top)) continue;
      const Eigen::Vector2d c = h.origin + h.cell * Eigen::Vector2d(x + 0.5, y + 0.5);
      s.points.emplace_back(static_cast<float>(c.x()), static_cast<float>(c.y()), top);
      s.normals.emplace_back(Eigen::Vector3f::UnitZ());
    }
  if (s.points.empty()) return false;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  s.top = s.points.front().cast<double>();
  for (const auto& p : s.points) {
    sum += p.cast<double>();
    if (p.z() > s.top.z()) s.top = p.cast<double>();
  }
  s.centroid = sum / static_cast<double>(s.points.size());
  s.hidden_fraction = 0;  // the shape is whole: its own width is the width
  out = std::move(s);
  return true;
}

std::vector<GraspCandidate> graspsOnFittedShape(const GraspEstimator& estimator, const Segments& segments, int segment,
                                                const ShapeFits& fits, const FitAcceptance& accept,
                                                const OccupancyQuery* occupancy) {
  Segment shaped;
  if (!fittedShapeSegment(segments, segment, fits, accept, shaped)) return {};
  std::vector<GraspCandidate> candidates = estimator.estimate(shaped, segment, occupancy);
  preferGraspsThatHoldOnFittedShapes(candidates, segment, fits, estimator.gripper());
  return candidates;
}

}  // namespace pilepick
