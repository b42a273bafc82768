#pragma once
// Internal to viz: what the pictures of decisions and paths draw with (OpenCV, BGR or RGB
// alike: the colours are given in the image's own channel order).
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "pilepick/core/camera.h"
#include "pilepick/core/oriented_box.h"

namespace pilepick::drawing {

inline bool project(const CameraModel& camera, const Eigen::Vector3d& world, cv::Point& out) {
  const auto px = pixelOf(camera, world);
  if (px) out = cv::Point(px->x(), px->y());
  return px.has_value();
}

// The outline of a box as the camera sees it: the convex hull of its projected corners.
inline void drawBox(cv::Mat& img, const CameraModel& camera, const OrientedBox& box, const cv::Scalar& colour) {
  std::vector<cv::Point> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d local(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
    cv::Point p;
    if (project(camera, box.center + box.rotation * local.cwiseProduct(box.size), p)) corners.push_back(p);
  }
  if (corners.size() < 3) return;
  std::vector<cv::Point> hull;
  cv::convexHull(corners, hull);
  cv::polylines(img, hull, true, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::polylines(img, hull, true, colour, 1, cv::LINE_AA);
}

inline void text(cv::Mat& img, const std::string& s, cv::Point at, double scale) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}


}  // namespace pilepick::drawing
