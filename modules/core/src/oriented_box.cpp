#include "pilepick/core/oriented_box.h"

#include <cmath>

namespace pilepick {

bool boxesOverlap(const OrientedBox& a, const OrientedBox& b) {
  const Eigen::Matrix3d ra = a.rotation.normalized().toRotationMatrix();
  const Eigen::Matrix3d rb = b.rotation.normalized().toRotationMatrix();
  const Eigen::Vector3d ha = 0.5 * a.size, hb = 0.5 * b.size;
  const Eigen::Matrix3d r = ra.transpose() * rb;           // b's axes in a's frame
  const Eigen::Vector3d t = ra.transpose() * (b.center - a.center);
  const Eigen::Matrix3d abs_r = r.cwiseAbs().array() + 1e-12;  // parallel edges: no false separations
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) > ha[i] + abs_r.row(i).dot(hb)) return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(r.col(j))) > abs_r.col(j).dot(ha) + hb[j]) return false;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ta = ha[i1] * abs_r(i2, j) + ha[i2] * abs_r(i1, j);
      const double tb = hb[j1] * abs_r(i, j2) + hb[j2] * abs_r(i, j1);
      if (std::abs(t[i2] * r(i1, j) - t[i1] * r(i2, j)) > ta + tb) return false;
    }
  return true;
}

}  // namespace pilepick
