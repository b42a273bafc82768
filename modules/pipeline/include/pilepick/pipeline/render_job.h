#pragma once
/// \file
/// \brief `pilepick render`: one scene file to the files a person and a program read.
#include <filesystem>
#include <string>

#include "pilepick/core/frame.h"
#include "pilepick/sensor/depth_camera.h"

namespace pilepick {

/// \brief Files written for one rendered frame.
struct RenderOutputs {
  bool pcd = true;      ///< cloud.pcd
  bool overlay = true;  ///< overlay.png
};

/// \brief frame.json: the camera and, per object, class and BOP-style mask statistics.
std::string encodeFrameJson(const Frame& frame, const std::string& scene_name);

/// \brief Writes rgb.png, depth.png (16-bit mm), cloud.pcd, visible.png (16-bit instance
/// map), mask/NNNNNN.png, mask_visib/NNNNNN.png, overlay.png and frame.json into `out`.
/// Each file is written under a temporary name and renamed.
void writeFrame(const Frame& frame, const std::filesystem::path& out, const std::string& scene_name,
                const RenderOutputs& what = {});

/// \brief Loads catalog and scene (all validation happens before anything is written),
/// renders, and writes the frame into `out`. Returns the frame.
Frame renderSceneFile(const std::string& scene_path, const std::string& catalog_path,
                      const std::filesystem::path& out, const RenderOptions& options = {});

}  // namespace pilepick
