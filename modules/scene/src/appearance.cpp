#include "pilepick/scene/appearance.h"

#include <cmath>

namespace pilepick {

Eigen::Vector3f Appearance::albedo(const Eigen::Vector3f& local, const Eigen::AlignedBox3f& box) const {
  const Eigen::Vector3f size = box.sizes().cwiseMax(1e-6f);
  const Eigen::Vector3f rel = (local - box.min()).cwiseQuotient(size);  // 0..1 per axis
  const float cell = size.maxCoeff() / static_cast<float>(count > 0 ? count : 1);
  auto odd = [](float x) { return (static_cast<long>(std::floor(x)) & 1) != 0; };
  bool label = false;
  switch (pattern) {
    case LabelPattern::Solid: break;
    case LabelPattern::Band: label = rel.z() >= from && rel.z() <= to; break;
    case LabelPattern::Stripes: label = odd(rel.z() * count); break;
    case LabelPattern::Sectors: {
      const float a = std::atan2(local.y(), local.x()) / (2 * static_cast<float>(M_PI)) + 0.5f;
      label = odd(a * count) && rel.z() >= from && rel.z() <= to;
      break;
    }
    case LabelPattern::Checker:
      label = odd(std::floor(local.x() / cell) + std::floor(local.y() / cell) + std::floor(local.z() / cell));
      break;
    case LabelPattern::Dots: {
      const Eigen::Vector3f q = local / cell;
      const Eigen::Vector3f d = q - q.array().round().matrix();
      label = d.norm() < 0.3f;
      break;
    }
    case LabelPattern::Split: label = rel.z() >= from; break;
  }
  return label ? label_colour : colour;
}

}  // namespace pilepick
