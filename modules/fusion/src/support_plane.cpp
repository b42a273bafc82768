#include "pilepick/fusion/support_plane.h"

#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

#include <pcl/ModelCoefficients.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/sac_segmentation.h>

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

  // PCL's RANSAC, as the cluster segmenter finds its support plane.
  pcl::PointCloud<pcl::PointXYZ>::Ptr sampled(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : pts) sampled->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  pcl::ModelCoefficients plane;
  pcl::PointIndices found;
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setOptimizeCoefficients(false);
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setMaxIterations(params.iterations);
  sac.setDistanceThreshold(params.inlier_distance);
  sac.setInputCloud(sampled);
  sac.segment(found, plane);
  if (plane.values.size() != 4 || found.indices.size() < params.min_inlier_share * static_cast<double>(pts.size())) return out;
  const Eigen::Vector3d raw(plane.values[0], plane.values[1], plane.values[2]);
  if (!(raw.norm() > 0)) return out;
  const Eigen::Vector3d best_n = raw.normalized();
  const double best_d = plane.values[3] / raw.norm();

  // Refit on the inliers, then on those within half the distance: the second pass drops
  // the feet of objects standing on the plane.
  Eigen::Vector3d normal = best_n, centroid;
  double offset = best_d;
  std::vector<Eigen::Vector3d> inliers;
  for (const double distance : {params.inlier_distance, 0.5 * params.inlier_distance}) {
    inliers.clear();
    for (const auto& p : pts)
      if (std::abs(normal.dot(p) + offset) < distance) inliers.push_back(p);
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
