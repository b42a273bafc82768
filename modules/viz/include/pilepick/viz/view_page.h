#pragma once
/// \file
/// \brief The interactive 3D page of a ViewScene: one self-contained HTML file (three.js
/// and the scene inlined, nothing fetched), each layer switchable, the camera turnable, a
/// block's coordinates and label on hover.
#include <string>

#include "pilepick/core/view_scene.h"

namespace pilepick {

/// \brief The page's bytes. Layers switched off in the scene start off; the URL hash
/// `#hide=a,b` / `#show=c` switches layers when the page opens.
std::string encodeViewPage(const ViewScene& scene);

}  // namespace pilepick
