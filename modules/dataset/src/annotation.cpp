#include "pilepick/dataset/annotation.h"

#include <cmath>
#include <stdexcept>

namespace pilepick {

std::vector<ObjectAnnotation> annotate(const Frame& frame, const std::vector<SceneObject>& objects,
                                       double min_visible_fraction) {
  if (frame.objects.size() != objects.size()) throw std::invalid_argument("annotate: frame and objects differ");
  const double image_area = static_cast<double>(frame.visible.pixels());
  std::vector<ObjectAnnotation> out;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    ObjectAnnotation a;
    a.class_id = objects[i].class_id;
    a.class_name = objects[i].class_name;
    const Mask& full = frame.objects[i].full;
    const Mask visible = frame.visibleMask(i);
    a.full = encodeRle(full);
    a.visible = encodeRle(visible);
    a.px_count_all = countPixels(full);
    a.px_count_visib = countPixels(visible);
    for (std::size_t p = 0; p < full.data.size(); ++p) a.px_count_valid += full.data[p] && std::isfinite(frame.depth.data[p]);
    a.bbox_obj = boundingBox(full);
    a.bbox_visib = boundingBox(visible);
    a.visib_fract = a.px_count_all ? static_cast<double>(a.px_count_visib) / a.px_count_all : 0.0;
    a.ignore = a.px_count_visib < min_visible_fraction * image_area;
    a.camera_T_object = frame.camera.pose.inverse() * objects[i].pose;
    out.push_back(std::move(a));
  }
  return out;
}

}  // namespace pilepick
