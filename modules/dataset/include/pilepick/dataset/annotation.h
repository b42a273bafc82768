#pragma once
/// \file
/// \brief The ground truth of one object in one view, as BOP and COCO-amodal record it.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "pilepick/core/frame.h"
#include "pilepick/core/rle.h"
#include "pilepick/scene/scene.h"

namespace pilepick {

/// \brief Masks, counts and pose of one object in one rendered view.
struct ObjectAnnotation {
  int class_id = 0;
  std::string class_name;
  Rle full, visible;                      ///< COCO RLE of the full (amodal) and visible masks
  std::size_t px_count_all = 0;           ///< full mask pixels
  std::size_t px_count_valid = 0;         ///< full mask pixels with a depth value
  std::size_t px_count_visib = 0;         ///< visible mask pixels
  PixelBox bbox_obj, bbox_visib;
  double visib_fract = 0;                 ///< px_count_visib / px_count_all (0 when not in view)
  bool ignore = false;                    ///< visible part below the dataset's minimum (COCO: a crowd region)
  Eigen::Isometry3d camera_T_object = Eigen::Isometry3d::Identity();
};

/// \brief Annotates every object of a frame rendered from `objects` (scene order).
/// Objects whose visible area is below `min_visible_fraction` of the image are flagged
/// ignore.
std::vector<ObjectAnnotation> annotate(const Frame& frame, const std::vector<SceneObject>& objects,
                                       double min_visible_fraction);

}  // namespace pilepick
