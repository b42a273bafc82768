#include "pilepick/decision/fitted_grasps.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "pilepick/core/grasp_check.h"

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
  std::vector<char> holds(candidates.size(), 0);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    GraspCandidate& c = candidates[k];
    if (!c.feasible) continue;
    const GraspCheck check = checkGrasp(c, gripper, segment, shapes, {});
    holds[k] = check.valid();
    c.on_fitted_shapes = check.valid() ? "holds" : check.reason;
  }
  std::vector<GraspCandidate> ordered;
  ordered.reserve(candidates.size());
  for (int pass : {1, 0})
    for (std::size_t k = 0; k < candidates.size(); ++k)
      if (candidates[k].feasible && holds[k] == pass) ordered.push_back(std::move(candidates[k]));
  for (auto& c : candidates)
    if (!c.feasible) ordered.push_back(std::move(c));
  candidates = std::move(ordered);
}

}  // namespace pilepick
