#pragma once
/// \file
/// \brief Reading the ground truth of a BOP split folder (pilepick's or a real BOP
/// dataset's) when no COCO-amodal file comes with it: scene_gt.json, scene_gt_info.json,
/// scene_camera.json and the mask/ and mask_visib/ PNGs of every scene.
#include <string>
#include <vector>

#include "pilepick/dataset/coco_amodal_reader.h"

namespace pilepick {

/// \brief Whether `dir` is a BOP split folder: it holds scene folders (six digits) with a
/// scene_gt.json.
bool isBopSplit(const std::string& dir);

/// \brief Every image of the split, file names relative to `dir`, image id = scene id x
/// 1 000 000 + image id, objects in scene_gt order (those outside the view left out, as the
/// COCO files leave them). An object is ignored when fewer than `min_visible_fraction` of
/// the image's pixels show it; a negative value takes the `min_visible_fraction` of the
/// dataset_info.json beside the split (pilepick's datasets), or 0. Throws InputError naming
/// the file and the field.
std::vector<GtImage> readBopSplit(const std::string& dir, double min_visible_fraction = -1);

}  // namespace pilepick
