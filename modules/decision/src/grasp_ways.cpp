#include "pilepick/decision/grasp_ways.h"

#include "pilepick/core/parallel.h"
#include "pilepick/decision/grasp_estimator.h"

namespace pilepick {

GraspWays graspWays(const Segments& segments, const GraspEstimator& grasps, const OccupancyQuery& occupancy,
                    int threads) {
  const int n = static_cast<int>(segments.size());
  GraspWays w;
  w.candidates.resize(n);
  w.graspable.assign(n, 0);
  w.in_way.assign(n, std::vector<double>(n, 0.0));
  forEachIndex(static_cast<std::size_t>(n), threads, [&](std::size_t k) {
    const int i = static_cast<int>(k);
    const std::vector<GraspCandidate>& candidates = w.candidates[i] = grasps.estimate(segments[i], i, &occupancy);
    // The judges weigh what the jaws meet: the suction cup finds a way past neighbours that
    // says little of which lies on which.
    int jaws = 0;
    for (const GraspCandidate& c : candidates) {
      if (c.tool != Tool::Jaws) continue;
      ++jaws;
      w.graspable[i] |= c.feasible;
      for (const int j : c.colliders)
        if (j >= 0 && j < n && j != i) w.in_way[i][j] += 1;
    }
    if (jaws > 0)
      for (double& v : w.in_way[i]) v /= static_cast<double>(jaws);
  });
  return w;
}

}  // namespace pilepick
