#include "pilepick/fusion/cluster_segmenter.h"

#include <algorithm>
#include <cmath>

#include <pcl/ModelCoefficients.h>
#include <pcl/filters/project_inliers.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/extract_polygonal_prism_data.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/convex_hull.h>

namespace pilepick {

Instances clusterInstances(const Image<float>& cloud, const CameraModel& camera, const ClusterConfig& config) {
  const int W = cloud.width, H = cloud.height, s = std::max(1, config.stride);
  // The strided points, with the pixel each came from.
  pcl::PointCloud<pcl::PointXYZ>::Ptr points(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<std::size_t> pixel_of;
  for (int v = 0; v < H; v += s)
    for (int u = 0; u < W; u += s) {
      const std::size_t p = static_cast<std::size_t>(v) * W + u;
      const Eigen::Vector3f x(cloud.data[3 * p], cloud.data[3 * p + 1], cloud.data[3 * p + 2]);
      if (!x.allFinite()) continue;
      if (config.region && !config.region->contains(camera.pose * x.cast<double>())) continue;
      points->push_back({x.x(), x.y(), x.z()});
      pixel_of.push_back(p);
    }
  if (points->size() < 3) return {};

  // Support plane (RANSAC), its convex hull, and the prism of points above it.
  pcl::ModelCoefficients::Ptr plane(new pcl::ModelCoefficients);
  pcl::PointIndices::Ptr plane_inliers(new pcl::PointIndices);
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setOptimizeCoefficients(true);
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setMaxIterations(500);
  sac.setDistanceThreshold(config.plane_distance);
  sac.setInputCloud(points);
  sac.segment(*plane_inliers, *plane);
  pcl::PointIndices::Ptr above(new pcl::PointIndices);
  if (plane_inliers->indices.size() >= 3) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr projected(new pcl::PointCloud<pcl::PointXYZ>), hull(new pcl::PointCloud<pcl::PointXYZ>);
    pcl::ProjectInliers<pcl::PointXYZ> project;
    project.setModelType(pcl::SACMODEL_PLANE);
    project.setInputCloud(points);
    project.setIndices(plane_inliers);
    project.setModelCoefficients(plane);
    project.filter(*projected);
    pcl::ConvexHull<pcl::PointXYZ> chull;
    chull.setDimension(2);
    chull.setInputCloud(projected);
    chull.reconstruct(*hull);
    if (hull->size() >= 3) {
      pcl::ExtractPolygonalPrismData<pcl::PointXYZ> prism;
      prism.setInputCloud(points);
      prism.setInputPlanarHull(hull);
      prism.setViewPoint(0, 0, 0);  // heights count towards the camera
      prism.setHeightLimits(config.min_height, config.max_height);
      prism.segment(*above);
    }
  }
  if (above->indices.empty()) return {};

  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(points, pcl::IndicesConstPtr(new pcl::Indices(above->indices)));
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> extract;
  extract.setClusterTolerance(config.cluster_tolerance);
  extract.setMinClusterSize(std::max(1, config.min_cluster_pixels / (s * s)));
  extract.setMaxClusterSize(std::numeric_limits<int>::max());
  extract.setSearchMethod(tree);
  extract.setInputCloud(points);
  extract.setIndices(above);
  extract.extract(clusters);
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const pcl::PointIndices& a, const pcl::PointIndices& b) { return a.indices.size() > b.indices.size(); });

  // Strided labels, then every valid full-resolution pixel takes the label of the strided
  // point of its cell when the two lie within the cluster tolerance.
  Image<std::uint16_t> labels(W, H, 1, 0);
  for (std::size_t c = 0; c < clusters.size(); ++c)
    for (const int idx : clusters[c].indices) labels.data[pixel_of[idx]] = static_cast<std::uint16_t>(c + 1);
  Instances out(clusters.size());
  for (auto& inst : out) {
    inst.class_id = 0;
    inst.score = 1.f;
    inst.full = Mask(W, H, 1, 0);
  }
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const std::size_t p = static_cast<std::size_t>(v) * W + u;
      const std::size_t anchor = static_cast<std::size_t>(v - v % s) * W + (u - u % s);
      const std::uint16_t label = labels.data[anchor];
      if (!label || !std::isfinite(cloud.data[3 * p + 2])) continue;
      const Eigen::Vector3f a(cloud.data[3 * anchor], cloud.data[3 * anchor + 1], cloud.data[3 * anchor + 2]);
      const Eigen::Vector3f x(cloud.data[3 * p], cloud.data[3 * p + 1], cloud.data[3 * p + 2]);
      if ((a - x).norm() <= config.cluster_tolerance) out[label - 1u].full.data[p] = 1;
    }
  for (auto& inst : out) {
    inst.visible = inst.full;
    inst.box = boundingBox(inst.full);
  }
  return out;
}

}  // namespace pilepick
