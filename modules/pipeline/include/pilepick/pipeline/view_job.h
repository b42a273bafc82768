#pragma once
/// \file
/// \brief `pilepick view`: octomaps, clouds, perception folders and plans drawn without a
/// display, as a tiled PNG of chosen views and as a self-contained 3D page.
#include <optional>
#include <string>
#include <vector>

#include "pilepick/core/camera.h"
#include "pilepick/core/image.h"
#include "pilepick/core/view_scene.h"

namespace pilepick {

/// \brief What to draw and how.
struct ViewJob {
  /// OctoMaps (.bt, .ot), PCD clouds, perception folders and plan.json files, in any mix;
  /// what each is comes from its content, not its name.
  std::vector<std::string> inputs;
  std::string png;   ///< the tiled picture; empty: none
  std::string html;  ///< the 3D page; empty: none
  std::vector<std::string> views{"top", "front", "side", "iso"};
  int width = 1280, height = 960;  ///< of the whole picture
  std::string camera;              ///< camera YAML: one more view, from that camera
  bool unknown = false;            ///< draw unknown space, faint
  double point_size = 0.003;       ///< edge of a cloud point's block (m)
  int threads = 0;                 ///< 0: all cores
};

/// \brief The layers, legend and notes of the job's inputs. Throws InputError naming the
/// file, the field and the problem for an input that cannot be read or drawn, or a plan
/// made on another map than an octree or perception folder beside it.
ViewScene loadViewScene(const ViewJob& job);

/// \brief The tiled picture of `scene`: `views` (and a view from `camera`, when given)
/// framed on the scene, with legend and notes.
Image<std::uint8_t> renderViewSheet(const ViewScene& scene, const std::vector<std::string>& views, int width,
                                    int height, const std::optional<CameraModel>& camera = {}, int threads = 0);

/// \brief Reads, draws and writes (each file atomically, after everything is read).
void runViewJob(const ViewJob& job);

}  // namespace pilepick
