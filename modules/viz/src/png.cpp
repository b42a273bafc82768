#include "pilepick/viz/png.h"

#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pilepick/core/error.h"

namespace pilepick {
namespace {

std::string encode(const cv::Mat& mat) {
  std::vector<unsigned char> buf;
  if (!cv::imencode(".png", mat, buf)) throw std::runtime_error("PNG encoding failed");
  return std::string(buf.begin(), buf.end());
}

cv::Mat readAny(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, "", "cannot open file (No such file or directory)");
  cv::Mat m = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (m.empty()) throw InputError(path, "", "not a readable PNG image");
  return m;
}

}  // namespace

std::string encodePng(const Image<std::uint8_t>& image) {
  if (image.channels != 1 && image.channels != 3) throw std::invalid_argument("encodePng: 1 or 3 channels");
  cv::Mat m(image.height, image.width, image.channels == 1 ? CV_8UC1 : CV_8UC3,
            const_cast<std::uint8_t*>(image.data.data()));
  if (image.channels == 1) return encode(m);
  cv::Mat bgr;
  cv::cvtColor(m, bgr, cv::COLOR_RGB2BGR);
  return encode(bgr);
}

std::string encodePng16(const Image<std::uint16_t>& image) {
  if (image.channels != 1) throw std::invalid_argument("encodePng16: 1 channel");
  cv::Mat m(image.height, image.width, CV_16UC1, const_cast<std::uint16_t*>(image.data.data()));
  return encode(m);
}

Image<std::uint8_t> readPng(const std::string& path) {
  cv::Mat m = readAny(path);
  if (m.depth() != CV_8U || (m.channels() != 1 && m.channels() != 3))
    throw InputError(path, "", "expected an 8-bit grey or RGB image");
  if (m.channels() == 3) cv::cvtColor(m, m, cv::COLOR_BGR2RGB);
  Image<std::uint8_t> out(m.cols, m.rows, m.channels());
  for (int v = 0; v < m.rows; ++v)
    std::memcpy(&out.data[static_cast<std::size_t>(v) * m.cols * m.channels()], m.ptr(v), m.cols * m.channels());
  return out;
}

Image<std::uint16_t> readPng16(const std::string& path) {
  cv::Mat m = readAny(path);
  if (m.depth() != CV_16U || m.channels() != 1) throw InputError(path, "", "expected a 16-bit single-channel image");
  Image<std::uint16_t> out(m.cols, m.rows, 1);
  for (int v = 0; v < m.rows; ++v)
    std::memcpy(&out.data[static_cast<std::size_t>(v) * m.cols], m.ptr(v), m.cols * 2);
  return out;
}

}  // namespace pilepick
