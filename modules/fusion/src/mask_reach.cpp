#include "pilepick/fusion/mask_reach.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <stdexcept>

namespace pilepick {
namespace {

/// The mask dilated by a square of side 2 px + 1, in two running-max passes over its box.
Mask dilated(const Mask& m, int px) {
  const PixelBox box = boundingBox(m);
  Mask out(m.width, m.height, 1, 0);
  if (box.width == 0) return out;
  const int x0 = std::max(0, box.x - px), x1 = std::min(m.width, box.x + box.width + px);
  const int y0 = std::max(0, box.y - px), y1 = std::min(m.height, box.y + box.height + px);
  Mask rows(m.width, m.height, 1, 0);
  for (int v = box.y; v < box.y + box.height; ++v)
    for (int u = box.x; u < box.x + box.width; ++u)
      if (m.at(u, v))
        for (int x = std::max(x0, u - px), end = std::min(x1, u + px + 1); x < end; ++x) rows.at(x, v) = 1;
  for (int v = box.y; v < box.y + box.height; ++v)
    for (int u = x0; u < x1; ++u)
      if (rows.at(u, v))
        for (int y = std::max(y0, v - px), end = std::min(y1, v + px + 1); y < end; ++y) out.at(u, y) = 1;
  return out;
}

}  // namespace

Instances reachingMasks(const Instances& instances, int px, const Mask& claimable) {
  if (px < 0) throw std::invalid_argument("reachingMasks: a negative reach");
  Instances out = instances;
  for (Instance& inst : out) {
    if (!inst.visible.empty() || inst.full.empty()) continue;
    if (inst.sure.empty()) inst.sure = inst.full;  // all of the mask was sure, the ring is not
    if (px > 0) inst.full = dilated(inst.full, px);
    if (!claimable.empty()) {
      if (claimable.width != inst.full.width || claimable.height != inst.full.height)
        throw std::invalid_argument("reachingMasks: the claimable pixels and the masks differ in size");
      for (std::size_t p = 0; p < claimable.data.size(); ++p) {
        inst.full.data[p] &= claimable.data[p];
        inst.sure.data[p] &= claimable.data[p];
      }
    }
    inst.box = boundingBox(inst.full);
  }
  return out;
}

Mask claimableSurface(const Image<float>& cloud, const CameraModel& camera, std::optional<double> support_height,
                      const std::optional<OrientedBox>& region, double clearance) {
  if (cloud.channels != 3) throw std::invalid_argument("claimableSurface: the cloud has no 3 channels");
  Mask out(cloud.width, cloud.height, 1, 0);
  for (std::size_t p = 0; p < out.data.size(); ++p) {
    const Eigen::Vector3d c(cloud.data[3 * p], cloud.data[3 * p + 1], cloud.data[3 * p + 2]);
    if (!std::isfinite(c.z())) continue;
    const Eigen::Vector3d x = camera.pose * c;
    out.data[p] = (!support_height || x.z() > *support_height + clearance) && (!region || region->contains(x));
  }
  return out;
}

Instances withOwnedSurfaces(const Instances& instances, const Image<std::uint16_t>& owners) {
  Instances out = instances;
  for (std::size_t i = 0; i < out.size(); ++i) {
    Instance& inst = out[i];
    if (inst.full.empty()) continue;  // nothing to grow: reachingMasks gave it no ring either
    if (inst.full.width != owners.width || inst.full.height != owners.height)
      throw std::invalid_argument("withOwnedSurfaces: instance " + std::to_string(i) + "'s mask and the owner map differ in size");
    const auto label = static_cast<std::uint16_t>(i + 1);
    bool grew = false;
    for (std::size_t p = 0; p < owners.data.size(); ++p)
      if (owners.data[p] == label && !inst.full.data[p]) {
        inst.full.data[p] = 1;
        if (!inst.sure.empty()) inst.sure.data[p] = 1;
        grew = true;
      }
    if (grew) inst.box = boundingBox(inst.full);
  }
  return out;
}

}  // namespace pilepick
