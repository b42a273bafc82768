#pragma once
/// \file
/// \brief A decision drawn over the image: the picking order numbered on the objects, the
/// grasp's fingers and jaw line, or the sweep's line, and the next action in words.
#include <string>
#include <vector>

#include "pilepick/core/action.h"
#include "pilepick/core/camera.h"
#include "pilepick/core/gripper.h"
#include "pilepick/core/image.h"
#include "pilepick/viz/overlay.h"

namespace pilepick {

/// \brief drawOverlay's picture of `instances` (indexed like the decision's segments) plus
/// the decision, projected through `camera`; `headline` is written across the top.
Image<std::uint8_t> drawDecision(const Image<std::uint8_t>& rgb, const std::vector<OverlayInstance>& instances,
                                 const CameraModel& camera, const GripperModel& gripper, const Decision& decision,
                                 const std::string& headline);

}  // namespace pilepick
