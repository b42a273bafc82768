#include "pilepick/core/pcd_writer.h"

#include <cstring>
#include <sstream>
#include <stdexcept>

namespace pilepick {

namespace {

std::string viewpointLine(const Eigen::Isometry3d& viewpoint) {
  const Eigen::Vector3d t = viewpoint.translation();
  const Eigen::Quaterniond q(viewpoint.linear());
  std::ostringstream s;
  s << "VIEWPOINT " << t.x() << ' ' << t.y() << ' ' << t.z() << ' ' << q.w() << ' ' << q.x() << ' ' << q.y() << ' '
    << q.z() << "\n";
  return s.str();
}

}  // namespace

std::string encodePcd(const Image<float>& xyz, const Image<std::uint8_t>* rgb,
                      const Eigen::Isometry3d& viewpoint) {
  if (xyz.channels != 3) throw std::invalid_argument("encodePcd: cloud needs 3 channels");
  if (rgb && (rgb->width != xyz.width || rgb->height != xyz.height || rgb->channels != 3))
    throw std::invalid_argument("encodePcd: colour image differs from cloud");
  std::ostringstream header;
  header << "# .PCD v0.7 - Point Cloud Data file format\n"
         << "VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
         << "WIDTH " << xyz.width << "\nHEIGHT " << xyz.height << "\n" << viewpointLine(viewpoint)
         << "POINTS " << xyz.pixels() << "\nDATA binary\n";
  std::string out = header.str();
  const std::size_t start = out.size();
  out.resize(start + xyz.pixels() * 16);
  char* p = out.data() + start;
  for (std::size_t i = 0; i < xyz.pixels(); ++i, p += 16) {
    std::memcpy(p, &xyz.data[i * 3], 12);
    std::uint32_t packed = 0xffffffu;
    if (rgb)
      packed = (std::uint32_t{rgb->data[i * 3]} << 16) | (std::uint32_t{rgb->data[i * 3 + 1]} << 8) |
               rgb->data[i * 3 + 2];
    std::memcpy(p + 12, &packed, 4);
  }
  return out;
}

std::string encodeLabelledPcd(const std::vector<LabelledPoint>& points, const Eigen::Isometry3d& viewpoint) {
  std::ostringstream header;
  header << "# .PCD v0.7 - Point Cloud Data file format\n"
         << "VERSION 0.7\nFIELDS x y z rgb label normal_x normal_y normal_z\nSIZE 4 4 4 4 4 4 4 4\n"
         << "TYPE F F F U U F F F\nCOUNT 1 1 1 1 1 1 1 1\nWIDTH " << points.size() << "\nHEIGHT 1\n"
         << viewpointLine(viewpoint) << "POINTS " << points.size() << "\nDATA binary\n";
  std::string out = header.str();
  const std::size_t start = out.size();
  out.resize(start + points.size() * 32);
  char* p = out.data() + start;
  for (const LabelledPoint& pt : points) {
    const std::uint32_t packed = (std::uint32_t{pt.rgb[0]} << 16) | (std::uint32_t{pt.rgb[1]} << 8) | pt.rgb[2];
    std::memcpy(p, pt.position.data(), 12);
    std::memcpy(p + 12, &packed, 4);
    std::memcpy(p + 16, &pt.label, 4);
    std::memcpy(p + 20, pt.normal.data(), 12);
    p += 32;
  }
  return out;
}

}  // namespace pilepick
