#include "pilepick/fusion/pcd_reader.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include "pilepick/core/error.h"

namespace pilepick {
namespace {

constexpr std::uint64_t kMaxPoints = 8192ull * 8192ull;

// WIDTH, HEIGHT and POINTS as the header writes them, bounded before PCL sizes anything by
// them: PCL allocates what they say and reads a negative one as a huge unsigned count.
void checkCounts(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::uint64_t width = 1, height = 1;
  std::string line;
  for (int n = 0; n < 64 && std::getline(in, line); ++n) {
    std::istringstream words(line);
    std::string key, value;
    words >> key >> value;
    if (key == "DATA") break;
    if (key != "WIDTH" && key != "HEIGHT" && key != "POINTS") continue;
    char* end = nullptr;
    const long long v = std::strtoll(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0' || v <= 0 || static_cast<std::uint64_t>(v) > kMaxPoints)
      throw InputError(file, key, "must be a count of 1.." + std::to_string(kMaxPoints) + " points, got '" + value + "'");
    if (key == "WIDTH") width = static_cast<std::uint64_t>(v);
    if (key == "HEIGHT") height = static_cast<std::uint64_t>(v);
  }
  if (width * height > kMaxPoints)
    throw InputError(file, "WIDTH/HEIGHT", "more than " + std::to_string(kMaxPoints) + " points (8192 x 8192)");
}

const pcl::PCLPointField* field(const pcl::PCLPointCloud2& blob, const char* name) {
  for (const auto& f : blob.fields)
    if (f.name == name) return &f;
  return nullptr;
}

/// The checked blob of `path`: header sane, x y z present as floats, data complete.
pcl::PCLPointCloud2 readBlob(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(file, "file", "does not exist or is not a file");
  if (std::filesystem::file_size(path, ec) == 0) throw InputError(file, "file", "is empty");
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);  // our one-line errors replace PCL's
  checkCounts(file);

  pcl::PCDReader reader;
  pcl::PCLPointCloud2 header;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, type = 0;
  unsigned int data_index = 0;
  // PCL indexes its header's lists unchecked on some malformed lines and throws from there.
  int header_read = -1;
  try {
    header_read = reader.readHeader(file, header, origin, orientation, version, type, data_index);
  } catch (const std::exception&) {
  }
  if (header_read < 0) throw InputError(file, "header", "is not a valid PCD header");
  if (header.fields.empty()) throw InputError(file, "header", "has no FIELDS: not a PCD file");
  if (header.width == 0 || header.height == 0) throw InputError(file, "POINTS", "the cloud has no points");
  if (static_cast<std::uint64_t>(header.width) * header.height > kMaxPoints)
    throw InputError(file, "WIDTH/HEIGHT", "more than 8192 x 8192 points");
  const pcl::PCLPointField *fx = field(header, "x"), *fy = field(header, "y"), *fz = field(header, "z");
  if (!fx || !fy || !fz) throw InputError(file, "FIELDS", "has no x y z");
  for (const auto* f : {fx, fy, fz})
    if (f->datatype != pcl::PCLPointField::FLOAT32) throw InputError(file, "TYPE", "x y z must be 32-bit floats");

  pcl::PCLPointCloud2 blob;
  int data_read = -1;
  try {
    data_read = reader.read(file, blob, origin, orientation, version);
  } catch (const std::exception&) {
  }
  if (data_read < 0) throw InputError(file, "DATA", "is truncated or corrupt");
  if (blob.data.size() < static_cast<std::size_t>(blob.width) * blob.height * blob.point_step)
    throw InputError(file, "DATA", "holds fewer points than WIDTH x HEIGHT");
  // x, y, z and the colour are read as 4 bytes each: SIZE must say so, whatever TYPE says.
  for (const char* name : {"x", "y", "z", "rgb", "rgba"})
    if (const pcl::PCLPointField* f = field(blob, name);
        f && (pcl::getFieldSize(f->datatype) != 4 || f->offset + 4 > blob.point_step))
      throw InputError(file, "SIZE", std::string(name) + " must be 4 bytes");
  return blob;
}

}  // namespace

RecordedCloud readPcd(const std::filesystem::path& path) {
  const pcl::PCLPointCloud2 blob = readBlob(path);
  const pcl::PCLPointField *fx = field(blob, "x"), *fy = field(blob, "y"), *fz = field(blob, "z");
  const pcl::PCLPointField* fc = field(blob, "rgb");
  if (!fc) fc = field(blob, "rgba");

  RecordedCloud out;
  const int W = static_cast<int>(blob.width), H = static_cast<int>(blob.height);
  out.cloud = Image<float>(W, H, 3, NAN);
  if (fc) out.rgb = Image<std::uint8_t>(W, H, 3, 0);
  for (std::size_t p = 0; p < out.cloud.pixels(); ++p) {
    const std::uint8_t* point = blob.data.data() + p * blob.point_step;
    float xyz[3];
    std::memcpy(&xyz[0], point + fx->offset, 4);
    std::memcpy(&xyz[1], point + fy->offset, 4);
    std::memcpy(&xyz[2], point + fz->offset, 4);
    const bool finite = std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]);
    if (finite) {
      for (int c = 0; c < 3; ++c) out.cloud.data[3 * p + c] = xyz[c];
      ++out.finite_points;
    }
    if (fc) {
      std::uint32_t packed;  // PCL packs colour as 0x00RRGGBB (alpha in the top byte for rgba)
      std::memcpy(&packed, point + fc->offset, 4);
      // The float NaN that stereo clouds write where matching failed is no colour. (Only
      // that pattern: a real colour with alpha 255 and red >= 128 has NaN bits too.)
      if ((packed & 0x7fffffffu) == 0x7fc00000u) packed = 0;
      out.rgb.data[3 * p] = static_cast<std::uint8_t>((packed >> 16) & 0xff);
      out.rgb.data[3 * p + 1] = static_cast<std::uint8_t>((packed >> 8) & 0xff);
      out.rgb.data[3 * p + 2] = static_cast<std::uint8_t>(packed & 0xff);
    }
  }
  return out;
}

std::vector<LabelledPoint> readLabelledPcd(const std::filesystem::path& path) {
  const pcl::PCLPointCloud2 blob = readBlob(path);
  const pcl::PCLPointField* fl = field(blob, "label");
  if (!fl || fl->datatype != pcl::PCLPointField::UINT32) throw InputError(path.string(), "FIELDS", "has no 32-bit label");
  const pcl::PCLPointField *fx = field(blob, "x"), *fy = field(blob, "y"), *fz = field(blob, "z");
  const pcl::PCLPointField *nx = field(blob, "normal_x"), *ny = field(blob, "normal_y"), *nz = field(blob, "normal_z");
  const pcl::PCLPointField* fc = field(blob, "rgb");
  const bool normals = nx && ny && nz;
  std::vector<LabelledPoint> out;
  out.reserve(static_cast<std::size_t>(blob.width) * blob.height);
  for (std::size_t p = 0; p < static_cast<std::size_t>(blob.width) * blob.height; ++p) {
    const std::uint8_t* point = blob.data.data() + p * blob.point_step;
    LabelledPoint lp;
    std::memcpy(&lp.position.x(), point + fx->offset, 4);
    std::memcpy(&lp.position.y(), point + fy->offset, 4);
    std::memcpy(&lp.position.z(), point + fz->offset, 4);
    if (!lp.position.allFinite()) continue;
    std::memcpy(&lp.label, point + fl->offset, 4);
    lp.normal = Eigen::Vector3f::UnitZ();
    if (normals) {
      std::memcpy(&lp.normal.x(), point + nx->offset, 4);
      std::memcpy(&lp.normal.y(), point + ny->offset, 4);
      std::memcpy(&lp.normal.z(), point + nz->offset, 4);
    }
    if (fc) {
      std::uint32_t packed;
      std::memcpy(&packed, point + fc->offset, 4);
      lp.rgb[0] = static_cast<std::uint8_t>(packed >> 16);
      lp.rgb[1] = static_cast<std::uint8_t>(packed >> 8);
      lp.rgb[2] = static_cast<std::uint8_t>(packed);
    }
    out.push_back(lp);
  }
  return out;
}

}  // namespace pilepick
