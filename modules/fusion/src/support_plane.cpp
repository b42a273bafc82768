#include "pilepick/fusion/support_plane.h"

#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

#include "pilepick/core/random.h"

namespace pilepick {
namespace {

// The least-squares plane through `points`: the normal is the direction of least spread.
bool fitPlane(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d& normal, Eigen::Vector3d& centroid) {
  if (points.size() < 3) return false;
  centroid.setZero();
  for (const auto& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  if (eig.info() != Eigen::Success) return false;
  normal = eig.eigenvectors().col(0).normalized();
  return normal.allFinite();
}

}  // namespace

SupportPlane estimateSupportPlane(const Image<float>& cloud, const SupportPlaneParams& params) {
  SupportPlane out;
  std::vector<Eigen::Vector3d> all;
  for (std::size_t i = 0; i < cloud.pixels(); ++i) {
    const float* p = &cloud.data[3 * i];
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) all.emplace_back(p[0], p[1], p[2]);
  }
  if (all.size() < 100) return out;
  // Every k-th point: the same spread over the image, the same points for the same cloud.
  const std::size_t step = std::max<std::size_t>(1, all.size() / params.max_samples);
  std::vector<Eigen::Vector3d> pts;
  for (std::size_t i = 0; i < all.size(); i += step) pts.push_back(all[i]);
  out.scored = pts.size();

  Rng rng(0x5dbb1e);
  std::size_t best_count = 0;
  Eigen::Vector3d best_n = Eigen::Vector3d::UnitZ();
  double best_d = 0;
  for (int it = 0; it < params.iterations; ++it) {
    const Eigen::Vector3d &a = pts[rng.below(pts.size())], &b = pts[rng.below(pts.size())], &c = pts[rng.below(pts.size())];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-9) continue;
    const Eigen::Vector3d unit = n.normalized();
    const double d = -unit.dot(a);
    std::size_t count = 0;
    for (const auto& p : pts) count += std::abs(unit.dot(p) + d) < params.inlier_distance;
    if (count > best_count) {
      best_count = count;
      best_n = unit;
      best_d = d;
    }
  }
  if (best_count < params.min_inlier_share * static_cast<double>(pts.size())) return out;

  // Refit on the inliers, twice: the second pass drops what the first plane's tilt let in.
  Eigen::Vector3d normal = best_n, centroid;
  double offset = best_d;
  std::vector<Eigen::Vector3d> inliers;
  for (int pass = 0; pass < 2; ++pass) {
    inliers.clear();
    for (const auto& p : pts)
      if (std::abs(normal.dot(p) + offset) < params.inlier_distance) inliers.push_back(p);
    if (!fitPlane(inliers, normal, centroid)) return out;
    offset = -normal.dot(centroid);
  }
  if (offset < 0) {  // the normal points to the camera (at the origin) when the offset is positive
    normal = -normal;
    offset = -offset;
  }
  double sq = 0;
  for (const auto& p : inliers) sq += std::pow(normal.dot(p) + offset, 2);
  out.found = true;
  out.normal = normal;
  out.offset = offset;
  out.inliers = inliers.size();
  out.residual = std::sqrt(sq / static_cast<double>(inliers.size()));

  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - normal.x() * normal;
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - normal.y() * normal;
  x.normalize();
  Eigen::Matrix3d camera_R_world;
  camera_R_world.col(0) = x;
  camera_R_world.col(1) = normal.cross(x);
  camera_R_world.col(2) = normal;
  Eigen::Isometry3d camera_T_world = Eigen::Isometry3d::Identity();
  camera_T_world.linear() = camera_R_world;
  camera_T_world.translation() = centroid - normal * (normal.dot(centroid) + offset);  // on the plane
  out.world_T_camera = camera_T_world.inverse();
  return out;
}

}  // namespace pilepick
