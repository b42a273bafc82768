#include "pilepick/paste/compose.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include "pilepick/core/random.h"

namespace pilepick {

std::optional<Blend> blendNamed(const std::string& name) {
  if (name == "none") return Blend::None;
  if (name == "gaussian") return Blend::Gaussian;
  if (name == "poisson") return Blend::Poisson;
  if (name == "mixed") return Blend::Mixed;
  return std::nullopt;
}

const char* toString(Blend b) {
  switch (b) {
    case Blend::None: return "none";
    case Blend::Gaussian: return "gaussian";
    case Blend::Poisson: return "poisson";
    default: return "mixed";
  }
}

namespace {

cv::Mat matOf(const Image<std::uint8_t>& im) {
  return cv::Mat(im.height, im.width, im.channels == 3 ? CV_8UC3 : CV_8UC1, const_cast<std::uint8_t*>(im.data.data()));
}

// The cut-out warped into the image: colours and a hard mask (255 on the paste).
struct Warped {
  cv::Mat rgb, mask;
  cv::Point2f at;
  double angle = 0;
  bool flipped = false;
};

Warped warp(const CutOut& c, const PasteSettings& s, Rng& rng) {
  cv::Mat rgb = matOf(c.rgb).clone(), mask = matOf(c.mask) * 255;
  const bool flipped = rng.uniform() < 0.5;
  if (flipped) {
    cv::flip(rgb, rgb, 1);
    cv::flip(mask, mask, 1);
  }
  const double longer = std::max(c.rgb.width, c.rgb.height);
  const double size = rng.uniform(s.min_size, s.max_size) * std::min(s.width, s.height);
  const double angle = rng.uniform(0, 360);
  const cv::Point2f at(static_cast<float>(rng.uniform(0.1, 0.9) * s.width), static_cast<float>(rng.uniform(0.1, 0.9) * s.height));
  cv::Mat m = cv::getRotationMatrix2D(cv::Point2f(c.rgb.width / 2.f, c.rgb.height / 2.f), angle, size / longer);
  m.at<double>(0, 2) += at.x - c.rgb.width / 2.0;
  m.at<double>(1, 2) += at.y - c.rgb.height / 2.0;
  Warped w;
  w.at = at;
  w.angle = angle;
  w.flipped = flipped;
  cv::warpAffine(rgb, w.rgb, m, cv::Size(s.width, s.height), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::warpAffine(mask, w.mask, m, cv::Size(s.width, s.height), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::threshold(w.mask, w.mask, 127, 255, cv::THRESH_BINARY);
  return w;
}

void jitterColour(cv::Mat& rgb, Rng& rng) {
  const double gain = rng.uniform(0.8, 1.2), bias = rng.uniform(-20, 20);
  rgb.convertTo(rgb, -1, gain, bias);
}

// Pastes `w` on `image` as `blend` says; the blend done.
Blend paste(cv::Mat& image, const Warped& w, Blend blend) {
  if (blend == Blend::Poisson) {
    const cv::Rect r = cv::boundingRect(w.mask);
    // seamlessClone needs the paste a pixel inside the image on every side.
    if (r.x > 1 && r.y > 1 && r.x + r.width < image.cols - 1 && r.y + r.height < image.rows - 1) {
      cv::Mat out;
      cv::seamlessClone(w.rgb, image, w.mask, cv::Point(r.x + r.width / 2, r.y + r.height / 2), out, cv::NORMAL_CLONE);
      image = out;
      return Blend::Poisson;
    }
    blend = Blend::Gaussian;
  }
  if (blend == Blend::None) {
    w.rgb.copyTo(image, w.mask);
    return Blend::None;
  }
  // Gaussian: the edge fades into what lies below, inside the mask only, so that nothing
  // of the cut-out's black surround bleeds out.
  cv::Mat alpha;
  w.mask.convertTo(alpha, CV_32F, 1.0 / 255);
  cv::Mat soft;
  cv::GaussianBlur(alpha, soft, cv::Size(), 1.5);
  alpha = cv::min(alpha, soft);  // the rim at about a half, full strength two sigmas in
  for (int y = 0; y < image.rows; ++y) {
    const float* a = alpha.ptr<float>(y);
    const cv::Vec3b* src = w.rgb.ptr<cv::Vec3b>(y);
    cv::Vec3b* dst = image.ptr<cv::Vec3b>(y);
    for (int x = 0; x < image.cols; ++x)
      if (a[x] > 0)
        for (int c = 0; c < 3; ++c) dst[x][c] = cv::saturate_cast<std::uint8_t>(a[x] * src[x][c] + (1 - a[x]) * dst[x][c]);
  }
  return Blend::Gaussian;
}

}  // namespace

PastedImage composeImage(const std::vector<CutOut>& cutouts, const std::vector<Image<std::uint8_t>>& backgrounds,
                         const PasteSettings& s, Rng& rng) {
  if (cutouts.empty() || backgrounds.empty()) throw std::invalid_argument("composeImage: no cut-outs or no backgrounds");
  std::map<std::string, std::vector<std::size_t>> by_class;
  for (std::size_t i = 0; i < cutouts.size(); ++i) by_class[cutouts[i].class_name].push_back(i);
  std::vector<const std::vector<std::size_t>*> classes;
  for (const auto& [name, members] : by_class) classes.push_back(&members);

  const Image<std::uint8_t>& bg = backgrounds[rng.below(backgrounds.size())];
  if (bg.width < s.width || bg.height < s.height) throw std::invalid_argument("composeImage: a background smaller than the image");
  const int x0 = static_cast<int>(rng.below(static_cast<std::uint64_t>(bg.width - s.width + 1)));
  const int y0 = static_cast<int>(rng.below(static_cast<std::uint64_t>(bg.height - s.height + 1)));
  cv::Mat image = matOf(bg)(cv::Rect(x0, y0, s.width, s.height)).clone();
  if (rng.uniform() < 0.5) cv::flip(image, image, 1);

  PastedImage out;
  out.visible = Image<std::uint16_t>(s.width, s.height, 1, 0);
  Image<float> height(s.width, s.height, 1, 0.f);
  for (int k = 0; k < s.per_image; ++k) {
    const std::vector<std::size_t>& members = *classes[rng.below(classes.size())];
    const CutOut& c = cutouts[members[rng.below(members.size())]];
    Warped w = warp(c, s, rng);
    if (s.colour_jitter) jitterColour(w.rgb, rng);
    const Blend wanted = s.blend == Blend::Mixed ? static_cast<Blend>(rng.below(3)) : s.blend;
    PastedObject o{c.class_name, c.class_id, c.source, Mask(s.width, s.height, 1, 0), Blend::None, w.at.x, w.at.y, w.angle,
                   w.flipped, 0};
    float base = 0;
    for (std::size_t p = 0; p < o.full.data.size(); ++p)
      if (w.mask.data[p]) {
        o.full.data[p] = 1;
        base = std::max(base, height.data[p]);
      }
    o.blend = countPixels(o.full) ? paste(image, w, wanted) : wanted;
    // It lies on the highest paste below it, its top flat.
    o.top = base + c.height;
    for (std::size_t p = 0; p < o.full.data.size(); ++p)
      if (o.full.data[p]) {
        height.data[p] = base + static_cast<float>(c.height);
        out.visible.data[p] = static_cast<std::uint16_t>(k + 1);
      }
    out.objects.push_back(std::move(o));
  }
  out.rgb = Image<std::uint8_t>(s.width, s.height, 3);
  std::copy(image.datastart, image.dataend, out.rgb.data.begin());
  out.depth = Image<float>(s.width, s.height, 1);
  for (std::size_t p = 0; p < height.data.size(); ++p) out.depth.data[p] = static_cast<float>(s.table_distance) - height.data[p];
  return out;
}

}  // namespace pilepick
