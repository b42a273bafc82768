#pragma once
/// \file
/// \brief Writing datasets in the BOP layout (the 6D-pose benchmark's format, which
/// BlenderProc writes) plus COCO-amodal annotations (as COCOA, D2SA and UOAIS use).
#include <filesystem>
#include <string>
#include <vector>

#include "pilepick/core/frame.h"
#include "pilepick/dataset/annotation.h"

namespace pilepick {

class Catalog;

/// \brief BOP's depth unit: depth PNG value x depth_scale = millimetres.
constexpr double kBopDepthScale = 0.1;

/// \brief One rendered view of a pile and its annotations.
struct AnnotatedView {
  Frame frame;
  std::vector<ObjectAnnotation> objects;
};

/// \brief Writes one BOP scene folder: rgb/, depth/, mask/ and mask_visib/ images named
/// IMID(_GTID).png, then scene_camera.json, scene_gt.json and scene_gt_info.json.
/// Returns the COCO-amodal images and annotations of the scene as JSON text, for
/// merging: image ids start at `first_image_id`; annotation id = image id x 1000 +
/// object index + 1, unique while a view has fewer than 1000 objects.
/// `relative_dir` is the scene folder relative to the dataset root, for file names.
std::string writeBopScene(const std::filesystem::path& scene_dir, const std::string& relative_dir,
                          int scene_id, const std::vector<AnnotatedView>& views, long first_image_id);

/// \brief camera.json: the dataset's nominal intrinsics and depth scale.
void writeBopCamera(const std::filesystem::path& root, const CameraModel& camera);

/// \brief camera.json (writeBopCamera), models/models_info.json and models/obj_XXXXXX.ply
/// (millimetres) for the classes in `class_names`.
void writeBopModels(const std::filesystem::path& root, const CameraModel& camera, const Catalog& catalog,
                    const std::vector<std::string>& class_names);

/// \brief The COCO-amodal file of a split: categories from the catalog and the images and
/// annotations of every scene fragment (in the order given).
std::string mergeCocoAmodal(const std::vector<std::string>& fragments, const Catalog& catalog,
                            const std::vector<std::string>& class_names, const std::string& description);

}  // namespace pilepick
