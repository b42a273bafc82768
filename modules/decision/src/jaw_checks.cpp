#include "jaw_checks.h"

#include <algorithm>
#include <array>

#include "pilepick/decision/grasp_estimator.h"

namespace pilepick {
namespace {

struct Part {
  const char* kind;
  const char* what;
  OrientedBox box;
};

std::array<Part, 4> partsAt(const GripperModel& gripper, const Eigen::Isometry3d& pose, double opening) {
  return {{{"finger blocked", "the finger on the +x side of the closing axis", gripper.fingerBox(pose, opening, +1)},
           {"finger blocked", "the finger on the -x side of the closing axis", gripper.fingerBox(pose, opening, -1)},
           {"palm blocked", "the palm", gripper.palmBox(pose)},
           {"approach blocked", "the approach column above the palm", gripper.approachBox(pose, opening)}}};
}

std::string collisionOf(const std::array<Part, 4>& parts, int index, const OccupancyQuery* occupancy, const BinGeometry& bin) {
  for (const Part& part : parts) {
    const std::string wall = bin.collision(part.box);
    if (!wall.empty()) return std::string("bin collision: ") + part.what + " " + wall;
    if (occupancy && occupancy->blocked(part.box, index))
      return std::string(part.kind) + ": " + part.what + " overlaps occupied or unknown space";
  }
  return "";
}

OrientedBox grown(OrientedBox b, double by) {
  b.size.x() += 2 * by;
  b.size.y() += 2 * by;
  return b;
}

}  // namespace

std::string checkJaws(GraspCandidate& c, int index, const OccupancyQuery* occupancy, const GripperModel& gripper,
                      const BinGeometry& bin, const GraspParams& params) {
  // The widest free opening of those tried; the narrowest needed one says why none is.
  const double needed = c.opening;
  for (const double extra : params.extra_openings) {
    const double wider = std::min(gripper.max_opening, needed + extra);
    if (wider > needed && collisionOf(partsAt(gripper, c.pose, wider), index, occupancy, bin).empty()) {
      c.opening = wider;
      break;
    }
  }
  const std::array<Part, 4> parts = partsAt(gripper, c.pose, c.opening);
  const std::string collision = c.opening > needed ? std::string() : collisionOf(parts, index, occupancy, bin);
  if (!collision.empty()) {
    // Who is in the way, so the decision can take them out of it.
    if (occupancy)
      for (const Part& part : parts)
        for (const int k : occupancy->occupants(part.box, index)) c.colliders.push_back(k);
    std::sort(c.colliders.begin(), c.colliders.end());
    c.colliders.erase(std::unique(c.colliders.begin(), c.colliders.end()), c.colliders.end());
    return collision;
  }
  // Room around the fingers: how many growths of both finger boxes stay free.
  int free_steps = 0;
  for (const double g : params.clearance_steps) {
    const bool free = !occupancy || (!occupancy->blocked(grown(parts[0].box, g), index) &&
                                     !occupancy->blocked(grown(parts[1].box, g), index));
    if (!free) break;  // a larger growth contains the smaller one
    ++free_steps;
  }
  c.clearance = params.clearance_steps.empty() ? 1.0 : double(free_steps) / params.clearance_steps.size();
  return "";
}

}  // namespace pilepick
