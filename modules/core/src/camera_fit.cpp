#include <cmath>
#include <stdexcept>

#include "pilepick/core/camera.h"
#include "pilepick/core/image.h"

namespace pilepick {
namespace {

/// Least-squares line y = a x + b.
struct LineFit {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  void add(double x, double y) {
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  bool solve(double& a, double& b) const {
    const double det = n * sxx - sx * sx;
    if (n < 2 || std::abs(det) < 1e-12 * n * n) return false;
    a = (n * sxy - sx * sy) / det;
    b = (sy - a * sx) / n;
    return true;
  }
};

}  // namespace

CameraModel fitIntrinsics(const Image<float>& cloud) {
  if (cloud.channels != 3) throw std::invalid_argument("fitIntrinsics: the cloud needs 3 channels");
  LineFit fu, fv;
  double zmin = INFINITY, zmax = 0;
  for (int v = 0; v < cloud.height; ++v)
    for (int u = 0; u < cloud.width; ++u) {
      const float x = cloud.at(u, v, 0), y = cloud.at(u, v, 1), z = cloud.at(u, v, 2);
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || z <= 0) continue;
      fu.add(x / z, u);
      fv.add(y / z, v);
      zmin = std::min<double>(zmin, z);
      zmax = std::max<double>(zmax, z);
    }
  if (fu.n < 100) throw std::invalid_argument("fewer than 100 finite points to fit intrinsics from");
  CameraModel c;
  c.width = cloud.width;
  c.height = cloud.height;
  if (!fu.solve(c.fx, c.cx) || !fv.solve(c.fy, c.cy) || c.fx <= 0 || c.fy <= 0)
    throw std::invalid_argument("the points do not fit a pinhole camera");
  c.near = std::max(0.01, 0.9 * zmin);
  c.far = 1.1 * zmax;
  c.pose = Eigen::Isometry3d::Identity();
  return c;
}

}  // namespace pilepick
