#include "pilepick/viz/graph_overlay.h"

#include <cstring>

#include <opencv2/imgproc.hpp>

namespace pilepick {

Image<std::uint8_t> drawOcclusionGraph(const Image<std::uint8_t>& rgb, const std::vector<OverlayInstance>& instances,
                                       const OcclusionGraph& graph) {
  Image<std::uint8_t> out = drawOverlay(rgb, instances);
  cv::Mat img(out.height, out.width, CV_8UC3, out.data.data());
  // Arrows start and end where drawOverlay wrote the labels.
  std::vector<cv::Point2d> anchor(instances.size(), cv::Point2d(-1, -1));
  for (std::size_t k = 0; k < instances.size(); ++k) {
    const OverlayInstance& inst = instances[k];
    const Mask& where = !inst.visible.empty() && countPixels(inst.visible) ? inst.visible : inst.full;
    const auto at = labelAnchor(where);
    if (at[0] >= 0) anchor[k] = cv::Point2d(at[0], at[1]);
  }
  for (const OcclusionEdge& e : graph.edges) {
    if (e.occluder < 0 || e.occludee < 0 || e.occluder >= static_cast<int>(anchor.size()) ||
        e.occludee >= static_cast<int>(anchor.size()))
      continue;
    const cv::Point2d a = anchor[e.occluder], b = anchor[e.occludee];
    if (a.x < 0 || b.x < 0) continue;
    // Stop short of the labels so the text stays readable.
    const cv::Point2d d = b - a;
    const double len = std::hypot(d.x, d.y);
    if (len < 20) continue;
    const cv::Point2d from = a + d * (8 / len), to = b - d * (8 / len);
    const cv::Scalar colour = e.ambiguous ? cv::Scalar(150, 150, 150) : cv::Scalar(255, 255, 255);
    cv::arrowedLine(img, from, to, cv::Scalar(0, 0, 0), 3, cv::LINE_AA, 0, 12 / len);
    cv::arrowedLine(img, from, to, colour, 1, cv::LINE_AA, 0, 12 / len);
  }
  return out;
}

}  // namespace pilepick
