#pragma once
/// \file
/// \brief Full masks that reach their object's whole seen surface.
///
/// A learned mask is coarse at its edge, and where two objects meet the edge of one often
/// stops short of its object's seen surface while its neighbour's spills over it. The points
/// there then go to the neighbour: a blocker's rim resting on the target is taken for the
/// target's own surface. So the ownership flood gets a ring around each learned mask to
/// claim as well, as an unsure edge: a pixel there is the object's only where its surface
/// runs on smoothly, or where it wins the flood over a neighbour's. Each mask then takes
/// in what its object was found to own. Perception leaves it off: it corrects misowned
/// pixels but did not raise the correct picks (docs/decision-maker-log.md).
#include <cstdint>
#include <optional>

#include "pilepick/core/camera.h"
#include "pilepick/core/image.h"
#include "pilepick/core/instances.h"
#include "pilepick/core/oriented_box.h"

namespace pilepick {

/// \brief The masks the ownership flood is to see: each full mask of `instances` grown by
/// `px` pixels (a square of side 2 px + 1), the ring unsure (outside Instance::sure) and what
/// was there as sure as it was, then cut to the pixels `claimable` holds (an empty mask: all),
/// so no mask takes the floor or the walls. Instances with a visible mask are left as they
/// are: their seen surface is given.
Instances reachingMasks(const Instances& instances, int px, const Mask& claimable = {});

/// \brief Pixels whose seen point (world frame) lies more than `clearance` metres above the
/// horizontal plane z = `support_height`, when given, and inside `region`, when given:
/// where an object's surface may be, off the floor and the walls.
Mask claimableSurface(const Image<float>& cloud, const CameraModel& camera, std::optional<double> support_height,
                      const std::optional<OrientedBox>& region, double clearance);

/// \brief `instances` with each full mask (and its sure part, when it has one) holding the
/// pixels `owners` gives it (owner = index + 1), and its box updated.
Instances withOwnedSurfaces(const Instances& instances, const Image<std::uint16_t>& owners);

}  // namespace pilepick
