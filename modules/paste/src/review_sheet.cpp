#include "pilepick/paste/review_sheet.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

namespace pilepick {

ReviewRow reviewRow(const std::string& label, const std::string& doubt, const Image<std::uint8_t>& photo, const Mask& mask) {
  const int h = kReviewHeight, w = std::max(1, photo.width * h / std::max(1, photo.height));
  ReviewRow r{label, doubt, Image<std::uint8_t>(w, h, 3), Mask(w, h, 1, 0)};
  const cv::Mat src(photo.height, photo.width, CV_8UC3, const_cast<std::uint8_t*>(photo.data.data()));
  const cv::Mat m(mask.height, mask.width, CV_8UC1, const_cast<std::uint8_t*>(mask.data.data()));
  cv::Mat small(h, w, CV_8UC3, r.photo.data.data()), small_mask(h, w, CV_8UC1, r.mask.data.data());
  cv::resize(src, small, small.size(), 0, 0, cv::INTER_AREA);
  cv::resize(m, small_mask, small_mask.size(), 0, 0, cv::INTER_NEAREST);
  return r;
}

Image<std::uint8_t> reviewSheet(const std::vector<ReviewRow>& rows) {
  constexpr int kGap = 6, kBar = 6, kText = 420;
  int widest = 1;
  for (const ReviewRow& r : rows) widest = std::max(widest, r.photo.width);
  const int width = kBar + 3 * (widest + kGap) + kText, row_h = kReviewHeight + kGap;
  Image<std::uint8_t> sheet(width, std::max(1, static_cast<int>(rows.size())) * row_h, 3, 255);
  cv::Mat out(sheet.height, sheet.width, CV_8UC3, sheet.data.data());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ReviewRow& r = rows[i];
    const int y = static_cast<int>(i) * row_h, w = r.photo.width, h = r.photo.height;
    if (!r.doubt.empty()) out(cv::Rect(0, y, kBar, h)).setTo(cv::Scalar(220, 30, 30));
    const cv::Mat photo(h, w, CV_8UC3, const_cast<std::uint8_t*>(r.photo.data.data()));
    const cv::Mat mask(h, w, CV_8UC1, const_cast<std::uint8_t*>(r.mask.data.data()));
    photo.copyTo(out(cv::Rect(kBar, y, w, h)));
    out(cv::Rect(kBar + widest + kGap, y, w, h)).setTo(cv::Scalar(0, 0, 0));
    out(cv::Rect(kBar + widest + kGap, y, w, h)).setTo(cv::Scalar(255, 255, 255), mask);
    cv::Mat cut = out(cv::Rect(kBar + 2 * (widest + kGap), y, w, h));
    cut.setTo(cv::Scalar(128, 128, 128));
    photo.copyTo(cut, mask);
    const int tx = kBar + 3 * (widest + kGap);
    cv::putText(out, r.label, cv::Point(tx, y + 22), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    cv::putText(out, r.doubt.empty() ? "ok" : r.doubt.substr(0, 60), cv::Point(tx, y + 44), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                r.doubt.empty() ? cv::Scalar(0, 120, 0) : cv::Scalar(200, 0, 0), 1, cv::LINE_AA);
    if (r.doubt.size() > 60)
      cv::putText(out, r.doubt.substr(60, 60), cv::Point(tx, y + 62), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(200, 0, 0), 1,
                  cv::LINE_AA);
  }
  return sheet;
}

}  // namespace pilepick
