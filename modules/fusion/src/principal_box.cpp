#include "pilepick/fusion/principal_box.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <vector>

namespace pilepick {
namespace {

/// Tight extents of the points along the columns of `axes` (a rotation).
OrientedBox fit(const std::vector<Eigen::Vector3f>& points, const Eigen::Matrix3d& axes) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& p : points) {
    const Eigen::Vector3d local = axes.transpose() * p.cast<double>();
    lo = lo.cwiseMin(local);
    hi = hi.cwiseMax(local);
  }
  OrientedBox box;
  box.rotation = Eigen::Quaterniond(axes).normalized();
  box.center = axes * (0.5 * (lo + hi));
  box.size = hi - lo;
  return box;
}

}  // namespace

OrientedBox principalBox(const std::vector<Eigen::Vector3f>& points) {
  if (points.empty()) return {};
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p.cast<double>();
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  // Eigen sorts eigenvalues ascending; pick the vertical-most axis as the box's third.
  int up = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(eig.eigenvectors()(2, k)) > std::abs(eig.eigenvectors()(2, up))) up = k;
  const int first = up == 2 ? 1 : 2;  // the longer of the two horizontal-most axes
  Eigen::Matrix3d axes;
  axes.col(2) = eig.eigenvectors().col(up);
  if (axes(2, 2) < 0) axes.col(2) = -axes.col(2);
  axes.col(0) = eig.eigenvectors().col(first);
  axes.col(1) = axes.col(2).cross(axes.col(0)).normalized();
  axes.col(0) = axes.col(1).cross(axes.col(2)).normalized();
  return fit(points, axes);
}

OrientedBox principalFootprint(const std::vector<Eigen::Vector3f>& points, double z_min, double z_max) {
  if (points.empty()) return {};
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p.head<2>().cast<double>();
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector2d d = p.head<2>().cast<double>() - mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d major = eig.eigenvectors().col(1);
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  axes.col(0) << major.x(), major.y(), 0;
  axes.col(1) << -major.y(), major.x(), 0;
  OrientedBox box = fit(points, axes);
  box.center.z() = 0.5 * (z_min + z_max);
  box.size.z() = std::max(0.0, z_max - z_min);
  return box;
}

OrientedBox boundedFootprint(const OrientedBox& box, const std::vector<Eigen::Vector3f>& anchor, double longest,
                             double second) {
  OrientedBox out = box;
  const Eigen::Matrix3d axes = box.rotation.toRotationMatrix();
  const int major = box.size.x() >= box.size.y() ? 0 : 1;
  Eigen::Vector3d local_center = axes.transpose() * box.center;
  for (int k = 0; k < 2; ++k) {
    const double limit = k == major ? longest : second;
    if (!(box.size[k] > limit)) continue;
    std::vector<double> t;
    t.reserve(anchor.size());
    for (const auto& p : anchor) t.push_back(axes.col(k).dot(p.cast<double>()));
    std::sort(t.begin(), t.end());
    // The window of length `limit` holding the most seen points (a mask that took some of a
    // neighbour's surface leaves them out), then the placement of it nearest the old centre.
    double start = local_center[k] - 0.5 * limit;
    std::size_t best = 0, first = 0, last = 0;
    for (std::size_t i = 0, j = 0; i < t.size(); ++i) {
      while (j < t.size() && t[j] <= t[i] + limit) ++j;
      if (j - i > best) best = j - i, first = i, last = j - 1;
    }
    if (best > 0) start = std::clamp(start, t[last] - limit, t[first]);
    local_center[k] = start + 0.5 * limit;
    out.size[k] = limit;
  }
  out.center = axes * local_center;
  return out;
}

}  // namespace pilepick
