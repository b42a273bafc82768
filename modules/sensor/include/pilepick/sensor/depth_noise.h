#pragma once
/// \file
/// \brief Depth noise of structured-light and stereo sensors, applied to a clean
/// depth image: lateral jitter, axial noise growing with depth (Nguyen et al., 2012),
/// and dropout on depth discontinuities. Seeded per pixel, so the result does not
/// depend on the thread count.
#include "pilepick/core/camera.h"
#include "pilepick/core/image.h"

namespace pilepick {

/// \brief The noisy depth image (NaN = no return) for clean `depth`.
Image<float> applyDepthNoise(const Image<float>& depth, const DepthNoise& noise);

}  // namespace pilepick
