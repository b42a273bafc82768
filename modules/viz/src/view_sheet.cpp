#include "pilepick/viz/view_sheet.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace pilepick {
namespace {

constexpr int kLine = 18;         // px per footer line
constexpr int kLegendWidth = 230;  // px per legend column
constexpr double kFont = 0.45;

int legendColumns(int width) { return std::max(1, (width / 2) / kLegendWidth); }

void write(cv::Mat& img, const std::string& s, cv::Point at, const cv::Scalar& colour = cv::Scalar(30, 30, 30)) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, kFont, colour, 1, cv::LINE_AA);
}

}  // namespace

SheetLayout sheetLayout(std::size_t views, const ViewScene& scene, int width, int height) {
  if (views == 0) throw std::invalid_argument("view: no view asked for");
  SheetLayout l;
  l.columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(views))));
  l.rows = static_cast<int>((views + l.columns - 1) / l.columns);
  const int legend_rows = static_cast<int>((scene.legend.size() + legendColumns(width) - 1) / legendColumns(width));
  const int lines = std::max(legend_rows, static_cast<int>(scene.notes.size()));
  l.footer_height = lines > 0 ? lines * kLine + 12 : 0;
  l.tile_width = width / l.columns;
  l.tile_height = (height - l.footer_height) / l.rows;
  if (l.tile_width < 16 || l.tile_height < 16)
    throw std::invalid_argument("view: " + std::to_string(width) + "x" + std::to_string(height) +
                                " leaves the views under 16 x 16 px");
  return l;
}

Image<std::uint8_t> composeSheet(const SheetLayout& l, const std::vector<Image<std::uint8_t>>& tiles,
                                 const std::vector<std::string>& names, const ViewScene& scene) {
  const int width = l.columns * l.tile_width;
  const int height = l.rows * l.tile_height + l.footer_height;
  cv::Mat sheet(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const Image<std::uint8_t>& t = tiles[i];
    if (t.width != l.tile_width || t.height != l.tile_height || t.channels != 3)
      throw std::invalid_argument("view: a tile does not have the layout's size");
    const int x = static_cast<int>(i % l.columns) * l.tile_width, y = static_cast<int>(i / l.columns) * l.tile_height;
    const cv::Mat tile(t.height, t.width, CV_8UC3, const_cast<std::uint8_t*>(t.data.data()));
    tile.copyTo(sheet(cv::Rect(x, y, t.width, t.height)));
    cv::rectangle(sheet, cv::Rect(x, y, t.width, t.height), cv::Scalar(200, 200, 200), 1);
    std::string caption = i < names.size() ? names[i] : "";
    if (i == 0 && !scene.title.empty()) caption = scene.title + " - " + caption;
    write(sheet, caption, cv::Point(x + 6, y + 16));
  }
  const int top = l.rows * l.tile_height;
  for (std::size_t i = 0; i < scene.notes.size(); ++i)
    write(sheet, scene.notes[i], cv::Point(6, top + 14 + static_cast<int>(i) * kLine));
  const int columns = legendColumns(width);
  for (std::size_t i = 0; i < scene.legend.size(); ++i) {
    const int x = width / 2 + static_cast<int>(i % columns) * kLegendWidth;
    const int y = top + 4 + static_cast<int>(i / columns) * kLine;
    const Rgb& c = scene.legend[i].colour;
    cv::rectangle(sheet, cv::Rect(x, y, 14, 12), cv::Scalar(c[0], c[1], c[2]), cv::FILLED);
    cv::rectangle(sheet, cv::Rect(x, y, 14, 12), cv::Scalar(60, 60, 60), 1);
    write(sheet, scene.legend[i].text, cv::Point(x + 20, y + 11));
  }
  Image<std::uint8_t> out(width, height, 3);
  std::copy(sheet.data, sheet.data + out.data.size(), out.data.begin());
  return out;
}

}  // namespace pilepick
