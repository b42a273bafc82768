#include "pilepick/core/pcd_writer.h"

#include <cstring>
#include <sstream>
#include <stdexcept>

namespace pilepick {

std::string encodePcd(const Image<float>& xyz, const Image<std::uint8_t>* rgb,
                      const Eigen::Isometry3d& viewpoint) {
  if (xyz.channels != 3) throw std::invalid_argument("encodePcd: cloud needs 3 channels");
  if (rgb && (rgb->width != xyz.width || rgb->height != xyz.height || rgb->channels != 3))
    throw std::invalid_argument("encodePcd: colour image differs from cloud");
  const Eigen::Vector3d t = viewpoint.translation();
  const Eigen::Quaterniond q(viewpoint.linear());
  std::ostringstream header;
  header << "# .PCD v0.7 - Point Cloud Data file format\n"
         << "VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
         << "WIDTH " << xyz.width << "\nHEIGHT " << xyz.height << "\nVIEWPOINT " << t.x() << ' '
         << t.y() << ' ' << t.z() << ' ' << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z()
         << "\nPOINTS " << xyz.pixels() << "\nDATA binary\n";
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

}  // namespace pilepick
