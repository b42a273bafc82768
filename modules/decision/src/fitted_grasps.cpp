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
  for (GraspCandidate& c : candidates) {
    if (!c.feasible) continue;
    const GraspCheck check = checkGrasp(c, gripper, segment, shapes, {});
    c.on_fitted_shapes = check.valid() ? "holds" : check.reason;
  }
  // Only feasible candidates can hold; the rest keep their order behind them.
  std::stable_partition(candidates.begin(), candidates.end(),
                        [](const GraspCandidate& c) { return c.on_fitted_shapes == "holds"; });
}

}  // namespace pilepick
