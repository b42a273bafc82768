#include "pilepick/viz/overlay.h"

#include <cmath>
#include <cstring>

#include <opencv2/imgproc.hpp>

namespace pilepick {
namespace {

cv::Mat asMat(const Mask& m) {
  return cv::Mat(m.height, m.width, CV_8UC1, const_cast<std::uint8_t*>(m.data.data()));
}

}  // namespace

std::array<int, 2> labelAnchor(const Mask& mask) {
  if (countPixels(mask) == 0) return {-1, -1};
  cv::Mat padded;
  // A border of background so that the image edge counts as the mask's border too.
  cv::copyMakeBorder(asMat(mask), padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::Mat dist;
  cv::distanceTransform(padded, dist, cv::DIST_L2, 3);
  cv::Point best;
  cv::minMaxLoc(dist, nullptr, nullptr, nullptr, &best);
  return {best.x - 1, best.y - 1};
}

std::array<std::uint8_t, 3> instanceColour(std::size_t index) {
  // Hues spaced by the golden angle stay distinct for any number of instances.
  const double hue = std::fmod(index * 137.508, 360.0) / 60.0;
  const double x = 1 - std::abs(std::fmod(hue, 2.0) - 1);
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hue)) {
    case 0: r = 1, g = x; break;
    case 1: r = x, g = 1; break;
    case 2: g = 1, b = x; break;
    case 3: g = x, b = 1; break;
    case 4: r = x, b = 1; break;
    default: r = 1, b = x; break;
  }
  auto c = [](double v) { return static_cast<std::uint8_t>(std::lround(40 + 215 * v)); };
  return {c(r), c(g), c(b)};
}

Image<std::uint8_t> drawOverlay(const Image<std::uint8_t>& rgb, const std::vector<OverlayInstance>& instances) {
  cv::Mat img(rgb.height, rgb.width, CV_8UC3);
  std::memcpy(img.data, rgb.data.data(), rgb.data.size());
  for (std::size_t k = 0; k < instances.size(); ++k) {
    const auto c = instanceColour(k);
    const OverlayInstance& inst = instances[k];
    if (inst.visible.empty()) continue;
    for (std::size_t i = 0; i < inst.visible.data.size(); ++i)
      if (inst.visible.data[i])
        for (int ch = 0; ch < 3; ++ch) img.data[i * 3 + ch] = static_cast<std::uint8_t>((img.data[i * 3 + ch] + c[ch]) / 2);
  }
  for (std::size_t k = 0; k < instances.size(); ++k) {
    const auto c = instanceColour(k);
    const cv::Scalar colour(c[0], c[1], c[2]);
    std::vector<std::vector<cv::Point>> contours;
    cv::Mat full = asMat(instances[k].full).clone();
    cv::findContours(full, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    cv::drawContours(img, contours, -1, colour, 1, cv::LINE_8);
  }
  for (std::size_t k = 0; k < instances.size(); ++k) {
    const OverlayInstance& inst = instances[k];
    const Mask& where = !inst.visible.empty() && countPixels(inst.visible) ? inst.visible : inst.full;
    const auto anchor = labelAnchor(where);
    if (anchor[0] < 0) continue;
    const std::string text = countPixels(inst.visible) || inst.visible.empty() ? inst.label : inst.label + " (hidden)";
    int base = 0;
    const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.4, 1, &base);
    const cv::Point at(anchor[0] - size.width / 2, anchor[1] + size.height / 2);
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  Image<std::uint8_t> out(rgb.width, rgb.height, 3);
  std::memcpy(out.data.data(), img.data, out.data.size());
  return out;
}

}  // namespace pilepick
