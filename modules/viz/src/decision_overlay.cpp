#include "pilepick/viz/decision_overlay.h"

#include <opencv2/imgproc.hpp>

#include "drawing.h"

namespace pilepick {

using namespace drawing;

Image<std::uint8_t> drawDecision(const Image<std::uint8_t>& rgb, const std::vector<OverlayInstance>& instances,
                                 const CameraModel& camera, const GripperModel& gripper, const Decision& decision,
                                 const std::string& headline) {
  Image<std::uint8_t> out = drawOverlay(rgb, instances);
  cv::Mat img(out.height, out.width, CV_8UC3, out.data.data());
  // The picking order: a numbered disc on each object, the target's in yellow.
  for (std::size_t k = 0; k < decision.order.size(); ++k) {
    const int s = decision.order[k];
    if (s < 0 || s >= static_cast<int>(instances.size())) continue;
    const Mask& where = countPixels(instances[s].visible) ? instances[s].visible : instances[s].full;
    auto at = labelAnchor(where);
    if (at[0] < 0) continue;
    const cv::Point c(at[0], at[1] - 14);
    const bool target = s == decision.target;
    cv::circle(img, c, 9, target ? cv::Scalar(255, 220, 0) : cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA);
    cv::circle(img, c, 9, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    const std::string n = std::to_string(k + 1);
    cv::putText(img, n, c + cv::Point(-4 * static_cast<int>(n.size()), 4), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  const Action& a = decision.action;
  if (a.kind == ActionKind::Grasp && a.grasp.tool == Tool::Suction) {
    const cv::Scalar green(60, 255, 60);
    drawBox(img, camera, gripper.cupBox(a.grasp.pose), green);
    cv::Point c;
    if (project(camera, a.grasp.pose.translation(), c)) {
      cv::circle(img, c, 4, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
      cv::circle(img, c, 4, green, 1, cv::LINE_AA);
    }
  } else if (a.kind == ActionKind::Grasp) {
    const cv::Scalar green(60, 255, 60);
    for (int side : {-1, 1}) drawBox(img, camera, gripper.fingerBox(a.grasp.pose, a.grasp.opening, side), green);
    cv::Point p0, p1;
    const Eigen::Vector3d x = a.grasp.pose.linear().col(0) * (a.grasp.opening / 2);
    if (project(camera, a.grasp.pose.translation() - x, p0) && project(camera, a.grasp.pose.translation() + x, p1)) {
      cv::line(img, p0, p1, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
      cv::line(img, p0, p1, green, 1, cv::LINE_AA);
    }
  } else if (a.kind == ActionKind::Sweep) {
    cv::Point p0, p1;
    if (project(camera, a.sweep.start, p0) && project(camera, a.sweep.end, p1)) {
      cv::arrowedLine(img, p0, p1, cv::Scalar(0, 0, 0), 5, cv::LINE_AA, 0, 0.08);
      cv::arrowedLine(img, p0, p1, cv::Scalar(255, 140, 0), 2, cv::LINE_AA, 0, 0.08);
    }
  }
  text(img, headline, cv::Point(8, 18), 0.5);
  return out;
}

}  // namespace pilepick
