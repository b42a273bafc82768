#include "pilepick/viz/png.h"

#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pilepick/core/error.h"
#include "pilepick/core/read_file.h"

namespace pilepick {
namespace {

std::string encode(const cv::Mat& mat) {
  std::vector<unsigned char> buf;
  if (!cv::imencode(".png", mat, buf)) throw std::runtime_error("PNG encoding failed");
  return std::string(buf.begin(), buf.end());
}

// The chunks of a PNG walked before any decoder sees it: libpng prints its own complaints
// on stderr, and a header may ask for any size. Returns the file's bytes; throws on a file
// that is not a whole PNG.
std::string checkedPng(const std::string& path) {
  std::string bytes = readWholeFile(path);
  static const char kSignature[] = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 8 || bytes.compare(0, 8, kSignature, 8) != 0) throw InputError(path, "", "not a readable PNG image");
  const auto u32 = [&](std::size_t at) {
    return (std::uint32_t(std::uint8_t(bytes[at])) << 24) | (std::uint32_t(std::uint8_t(bytes[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(bytes[at + 2])) << 8) | std::uint32_t(std::uint8_t(bytes[at + 3]));
  };
  constexpr std::uint32_t kMaxSide = 16384;
  bool ended = false;
  for (std::size_t at = 8; !ended;) {
    if (at + 12 > bytes.size()) throw InputError(path, "", "truncated PNG: a chunk header runs past the end of the file");
    const std::uint32_t length = u32(at);
    const std::string type = bytes.substr(at + 4, 4);
    if (length > bytes.size() - at - 12) throw InputError(path, type, "truncated PNG: the chunk runs past the end of the file");
    if (type == "IHDR") {
      if (length < 8) throw InputError(path, "IHDR", "too short");
      const std::uint32_t w = u32(at + 8), h = u32(at + 12);
      if (w == 0 || h == 0 || w > kMaxSide || h > kMaxSide)
        throw InputError(path, "IHDR", "image size " + std::to_string(w) + " x " + std::to_string(h) + " outside 1.." +
                                           std::to_string(kMaxSide) + " per side");
    }
    ended = type == "IEND";
    at += 12 + length;
  }
  return bytes;
}

cv::Mat readAny(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, "", "cannot open file (No such file or directory)");
  const std::string bytes = checkedPng(path);
  cv::Mat m = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())),
                           cv::IMREAD_UNCHANGED);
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
