#include "pilepick/viz/path_drawing.h"

#include <array>
#include <cmath>
#include <sstream>

#include "drawing.h"

namespace pilepick {
namespace {

Rgb colourOf(WaypointKind k) {
  switch (k) {
    case WaypointKind::Free: return {0, 220, 255};
    case WaypointKind::Approach: return {255, 220, 0};
    case WaypointKind::Lift: return {60, 255, 60};
    case WaypointKind::Transfer: return {255, 60, 255};
    case WaypointKind::Sweep: return {255, 140, 0};
    case WaypointKind::Start: break;
  }
  return {255, 255, 255};
}

constexpr Rgb kHeld{200, 200, 200};
constexpr float kTrackRadius = 0.002f;  // m

// The held object in the world at a waypoint (the path keeps it in the tool frame).
OrientedBox heldAt(const Path& path, const Waypoint& w) { return path.held_box.movedBy(w.pose); }

std::vector<OrientedBox> gripperAt(const GripperModel& g, const Path& path, const Waypoint& w) {
  return g.boxes(w.pose, w.opening, path.action == ActionKind::Grasp ? path.tool : Tool::Jaws);
}

std::string headline(const Path& path) {
  std::ostringstream out;
  out << toString(path.action);
  if (path.segment >= 0) out << " segment " << path.segment;
  if (path.found)
    out << ": " << path.waypoints.size() << " waypoints, " << std::lround(1000 * path.stats.planning_time) << " ms";
  else
    out << ": no path - " << path.reason;
  return out.str();
}

}  // namespace

Image<std::uint8_t> drawPath(const Image<std::uint8_t>& rgb, const CameraModel& camera, const GripperModel& gripper,
                             const Path& path) {
  Image<std::uint8_t> out = rgb;
  cv::Mat img(out.height, out.width, CV_8UC3, out.data.data());
  const auto scalar = [](const Rgb& c) { return cv::Scalar(c[0], c[1], c[2]); };
  for (std::size_t k = 1; k < path.waypoints.size(); ++k) {
    const Waypoint &a = path.waypoints[k - 1], &b = path.waypoints[k];
    cv::Point pa, pb;
    if (!drawing::project(camera, a.pose.translation(), pa) || !drawing::project(camera, b.pose.translation(), pb)) continue;
    cv::line(img, pa, pb, cv::Scalar(0, 0, 0), 4, cv::LINE_AA);
    cv::line(img, pa, pb, scalar(colourOf(b.kind)), 2, cv::LINE_AA);
  }
  for (std::size_t k = 1; k < path.waypoints.size(); ++k) {
    const Waypoint& w = path.waypoints[k];
    for (const OrientedBox& box : gripperAt(gripper, path, w)) drawing::drawBox(img, camera, box, scalar(colourOf(w.kind)));
    if (w.holding && w.kind == WaypointKind::Lift) drawing::drawBox(img, camera, heldAt(path, w), scalar(kHeld));
  }
  drawing::text(img, headline(path).substr(0, 110), cv::Point(8, 20), 0.5);
  return out;
}

ViewLayer pathLayer(const Path& path, const GripperModel& gripper) {
  ViewLayer layer;
  layer.name = "path";
  for (std::size_t k = 0; k < path.waypoints.size(); ++k) {
    const Waypoint& w = path.waypoints[k];
    for (const OrientedBox& b : gripperAt(gripper, path, w)) layer.boxes.push_back({b, colourOf(w.kind)});
    if (w.holding) layer.boxes.push_back({heldAt(path, w), kHeld});
    if (k == 0) continue;
    const Eigen::Vector3d a = path.waypoints[k - 1].pose.translation(), b = w.pose.translation();
    if ((b - a).norm() < 1e-9) continue;
    ViewTube tube;
    tube.points = {a.cast<float>(), b.cast<float>()};
    tube.radius = kTrackRadius;
    tube.colour = colourOf(w.kind);
    layer.tubes.push_back(tube);
  }
  return layer;
}

std::string encodePathPly(const Path& path, const GripperModel& gripper) {
  const ViewLayer layer = pathLayer(path, gripper);
  std::vector<ViewBox> boxes = layer.boxes;
  // The track: a thin box from one tool centre to the next.
  for (const ViewTube& t : layer.tubes) {
    const Eigen::Vector3d a = t.points[0].cast<double>(), b = t.points[1].cast<double>();
    const double length = (b - a).norm();
    OrientedBox tube;
    tube.center = 0.5 * (a + b);
    tube.size = Eigen::Vector3d(2 * t.radius, 2 * t.radius, length);
    tube.rotation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (b - a) / length);
    boxes.push_back({tube, t.colour});
  }
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\ncomment pilepick path: " << toString(path.action)
      << (path.found ? "" : " (no path)") << ", metres, world frame\nelement vertex " << 8 * boxes.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
         "property uchar blue\nelement face "
      << 12 * boxes.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const ViewBox& b : boxes)
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d local(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
      const Eigen::Vector3d p = b.box.center + b.box.rotation * local.cwiseProduct(b.box.size);
      out << static_cast<float>(p.x()) << ' ' << static_cast<float>(p.y()) << ' ' << static_cast<float>(p.z()) << ' '
          << int(b.colour[0]) << ' ' << int(b.colour[1]) << ' ' << int(b.colour[2]) << '\n';
    }
  // Corner i has bit 0 = +x, bit 1 = +y, bit 2 = +z; two outward triangles per face.
  static const int kFaces[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                                    {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  for (std::size_t b = 0; b < boxes.size(); ++b)
    for (const auto& f : kFaces) out << "3 " << 8 * b + f[0] << ' ' << 8 * b + f[1] << ' ' << 8 * b + f[2] << '\n';
  return out.str();
}

}  // namespace pilepick
