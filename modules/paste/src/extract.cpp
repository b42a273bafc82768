#include "pilepick/paste/extract.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace pilepick {

Extraction extractObject(const Image<std::uint8_t>& photo, const ExtractSettings& s) {
  Extraction e;
  e.mask = Mask(photo.width, photo.height, 1, 0);
  const cv::Mat rgb(photo.height, photo.width, CV_8UC3, const_cast<std::uint8_t*>(photo.data.data()));
  // Canny on each colour plane, the edges joined: an object as bright as its backdrop
  // (red on green) has edges in colour that a grey image loses.
  std::vector<cv::Mat> planes;
  cv::split(rgb, planes);
  cv::Mat edges = cv::Mat::zeros(photo.height, photo.width, CV_8UC1);
  for (cv::Mat& plane : planes) {
    if (s.blur_sigma > 0) cv::GaussianBlur(plane, plane, cv::Size(), s.blur_sigma);
    cv::Mat plane_edges;
    cv::Canny(plane, plane_edges, s.canny_low, s.canny_high);
    edges |= plane_edges;
  }
  const cv::Mat kernel =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * s.close_px + 1, 2 * s.close_px + 1));
  if (s.close_px > 0) cv::dilate(edges, edges, kernel);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(edges, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) {
    e.doubt = "no edges found: the object may share the background's colour";
    return e;
  }
  const auto largest = std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  cv::Mat filled = cv::Mat::zeros(photo.height, photo.width, CV_8UC1);
  cv::drawContours(filled, contours, static_cast<int>(largest - contours.begin()), cv::Scalar(1), cv::FILLED);
  // The dilation moved the outer contour out by close_px: erode it back. Edges lie on the
  // boundary's pixel centres, half a pixel inside the object's rim.
  if (s.close_px > 0) cv::erode(filled, filled, kernel);
  std::copy(filled.datastart, filled.dataend, e.mask.data.begin());
  // Canny puts an edge on either side of a step: the rim's pixels of the backdrop's colour
  // are the backdrop's.
  const auto bg = backdropColour(s.backdrop);
  auto likeBackground = [&](std::size_t p) {
    double d2 = 0;
    for (int c = 0; c < 3; ++c) d2 += std::pow(double(photo.data[p * 3 + c]) - bg[c], 2);
    return d2 <= s.colour_tolerance * s.colour_tolerance;
  };
  cv::Mat inner;
  cv::erode(filled, inner, cv::Mat());
  for (std::size_t p = 0; p < e.mask.data.size(); ++p)
    if (e.mask.data[p] && !inner.data[p] && likeBackground(p)) e.mask.data[p] = 0;
  e.box = boundingBox(e.mask);
  const double area = static_cast<double>(countPixels(e.mask)), photo_area = static_cast<double>(photo.pixels());
  std::vector<cv::Point> hull;
  cv::convexHull(*largest, hull);
  const double hull_area = std::max(1.0, cv::contourArea(hull) - s.close_px * cv::arcLength(hull, true));
  std::size_t like_background = 0;
  for (std::size_t p = 0; p < e.mask.data.size(); ++p) like_background += e.mask.data[p] && likeBackground(p);
  char why[160] = "";
  if (area < s.min_area * photo_area)
    std::snprintf(why, sizeof why, "the mask covers %.1f %% of the photo, below min_area", 100 * area / photo_area);
  else if (area > s.max_area * photo_area)
    std::snprintf(why, sizeof why, "the mask covers %.1f %% of the photo, above max_area", 100 * area / photo_area);
  else if (area < s.min_solidity * hull_area)
    std::snprintf(why, sizeof why, "the mask fills %.0f %% of its convex hull: its edges may not have closed",
                  100 * area / hull_area);
  else if (like_background >= s.shared_colour_share * area)
    std::snprintf(why, sizeof why, "%.0f %% of the mask has the background's colour (%s): the object may share it",
                  100 * like_background / area, toString(s.backdrop));
  else if (e.box.x == 0 || e.box.y == 0 || e.box.x + e.box.width == photo.width || e.box.y + e.box.height == photo.height)
    std::snprintf(why, sizeof why, "the mask touches the photo's border: the object may be cut off");
  e.doubt = why;
  return e;
}

}  // namespace pilepick
