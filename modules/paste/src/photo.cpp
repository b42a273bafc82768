#include "pilepick/paste/photo.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pilepick/core/error.h"
#include "pilepick/core/read_file.h"
#include "pilepick/viz/png.h"

namespace pilepick {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

constexpr int kMaxSide = 16384;

// A JPEG's size from its start-of-frame marker, read before the decoder allocates it.
void checkJpegSize(const std::string& path, const std::string& bytes) {
  if (bytes.size() < 4 || static_cast<unsigned char>(bytes[0]) != 0xFF || static_cast<unsigned char>(bytes[1]) != 0xD8)
    throw InputError(path, "", "not a readable JPEG image");
  for (std::size_t at = 2; at + 9 < bytes.size();) {
    if (static_cast<unsigned char>(bytes[at]) != 0xFF) throw InputError(path, "", "not a readable JPEG image (a marker is missing)");
    const unsigned marker = static_cast<unsigned char>(bytes[at + 1]);
    const std::size_t length = (std::size_t(static_cast<unsigned char>(bytes[at + 2])) << 8) | static_cast<unsigned char>(bytes[at + 3]);
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
      const int h = (static_cast<unsigned char>(bytes[at + 5]) << 8) | static_cast<unsigned char>(bytes[at + 6]);
      const int w = (static_cast<unsigned char>(bytes[at + 7]) << 8) | static_cast<unsigned char>(bytes[at + 8]);
      if (w < 1 || h < 1 || w > kMaxSide || h > kMaxSide)
        throw InputError(path, "SOF", "image size " + std::to_string(w) + " x " + std::to_string(h) + " outside 1.." +
                                          std::to_string(kMaxSide) + " per side");
      return;
    }
    at += 2 + length;
  }
  throw InputError(path, "", "truncated JPEG: no frame header");
}

}  // namespace

bool isPhotoFile(const std::string& path) {
  const std::string e = lowerExtension(path);
  return e == ".png" || e == ".jpg" || e == ".jpeg";
}

Image<std::uint8_t> readPhoto(const std::string& path) {
  const std::string e = lowerExtension(path);
  if (e == ".png") {
    Image<std::uint8_t> png = readPng(path);
    if (png.channels == 3) return png;
    Image<std::uint8_t> rgb(png.width, png.height, 3);
    for (std::size_t p = 0; p < png.pixels(); ++p)
      for (int c = 0; c < 3; ++c) rgb.data[p * 3 + c] = png.data[p];
    return rgb;
  }
  if (e != ".jpg" && e != ".jpeg") throw InputError(path, "", "not a photo (.png, .jpg or .jpeg)");
  const std::string bytes = readWholeFile(path);
  checkJpegSize(path, bytes);
  cv::Mat bgr;
  try {
    bgr = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())), cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
  }
  if (bgr.empty()) throw InputError(path, "", "not a readable JPEG image");
  Image<std::uint8_t> rgb(bgr.cols, bgr.rows, 3);
  cv::Mat out(bgr.rows, bgr.cols, CV_8UC3, rgb.data.data());
  cv::cvtColor(bgr, out, cv::COLOR_BGR2RGB);
  return rgb;
}

}  // namespace pilepick
