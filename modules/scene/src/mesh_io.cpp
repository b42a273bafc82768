#include "pilepick/scene/mesh_io.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "pilepick/core/error.h"
#include "pilepick/core/read_file.h"

namespace pilepick {
namespace {

// Checks a finished mesh: finite coordinates, indices in range, something to render.
void validate(const std::string& path, const TriangleMesh& m) {
  if (m.triangles.empty()) throw InputError(path, "faces", "no triangles");
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    if (!m.vertices[i].allFinite()) throw InputError(path, "vertex " + std::to_string(i), "coordinate is not finite");
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (m.triangles[i][k] >= m.vertices.size())
        throw InputError(path, "face " + std::to_string(i),
                         "vertex index " + std::to_string(m.triangles[i][k]) + " out of range (" +
                             std::to_string(m.vertices.size()) + " vertices)");
}

void addFan(TriangleMesh& m, const std::vector<long>& poly, const std::string& path, const std::string& where) {
  if (poly.size() < 3) throw InputError(path, where, "face with fewer than 3 vertices");
  for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
    for (long idx : {poly[0], poly[k], poly[k + 1]})
      if (idx < 0) throw InputError(path, where, "negative vertex index");
    m.triangles.emplace_back(poly[0], poly[k], poly[k + 1]);
  }
}

TriangleMesh readObj(const std::string& path, const std::string& text) {
  TriangleMesh m;
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    const std::string where = "line " + std::to_string(n);
    if (tag == "v") {
      // strtof, unlike operator>>, reads "nan" and "inf", which validate() then reports.
      Eigen::Vector3f v;
      for (int k = 0; k < 3; ++k) {
        std::string item;
        char* end = nullptr;
        if (ls >> item) v[k] = std::strtof(item.c_str(), &end);
        if (!end || *end != '\0') throw InputError(path, where, "vertex needs 3 numbers");
      }
      m.vertices.push_back(v);
    } else if (tag == "f") {
      std::vector<long> poly;
      std::string item;
      while (ls >> item) {
        char* end = nullptr;
        long idx = std::strtol(item.c_str(), &end, 10);
        if (end == item.c_str()) throw InputError(path, where, "bad face index '" + item + "'");
        // OBJ counts from 1; negative indices count back from the last vertex.
        idx = idx > 0 ? idx - 1 : static_cast<long>(m.vertices.size()) + idx;
        if (idx < 0 || idx >= static_cast<long>(m.vertices.size()))
          throw InputError(path, where, "vertex index '" + item + "' out of range");
        poly.push_back(idx);
      }
      addFan(m, poly, path, where);
    }
  }
  return m;
}

TriangleMesh readStl(const std::string& path, const std::string& bytes) {
  TriangleMesh m;
  const bool ascii_header = bytes.compare(0, 5, "solid") == 0;
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    // A binary STL's size is fixed by its count; an ASCII one starting "solid" is not.
    if (bytes.size() == 84 + 50ull * n || !ascii_header) {
      if (bytes.size() < 84 + 50ull * n)
        throw InputError(path, "triangles", "file truncated: header says " + std::to_string(n) + " triangles");
      for (std::uint32_t t = 0; t < n; ++t) {
        const char* p = bytes.data() + 84 + 50ull * t + 12;
        for (int k = 0; k < 3; ++k) {
          float xyz[3];
          std::memcpy(xyz, p + 12 * k, 12);
          m.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
        }
        m.triangles.emplace_back(3 * t, 3 * t + 1, 3 * t + 2);
      }
      return m;
    }
  }
  if (!ascii_header) throw InputError(path, "header", "neither binary nor ASCII STL");
  std::istringstream in(bytes);
  std::string word;
  std::vector<long> poly;
  while (in >> word) {
    if (word == "vertex") {
      Eigen::Vector3f v;
      if (!(in >> v.x() >> v.y() >> v.z()))
        throw InputError(path, "facet " + std::to_string(m.triangles.size()), "vertex needs 3 numbers");
      poly.push_back(static_cast<long>(m.vertices.size()));
      m.vertices.push_back(v);
    } else if (word == "endloop") {
      addFan(m, poly, path, "facet " + std::to_string(m.triangles.size()));
      poly.clear();
    }
  }
  return m;
}

TriangleMesh readPly(const std::string& path, const std::string& bytes) {
  const std::size_t header_end = bytes.find("end_header");
  if (bytes.compare(0, 3, "ply") != 0 || header_end == std::string::npos)
    throw InputError(path, "header", "not a PLY file");
  std::istringstream header(bytes.substr(0, header_end));
  std::string line, format;
  long n_vertex = -1, n_face = -1;
  std::vector<std::string> vertex_types;  // type of each vertex property, in order
  int x_index = -1, y_index = -1, z_index = -1;
  std::string face_count_type, face_index_type, current;
  while (std::getline(header, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "format") {
      ls >> format;
    } else if (tag == "element") {
      long count = -1;
      ls >> current >> count;
      if (count < 0) throw InputError(path, "element " + current, "bad count");
      if (current == "vertex") n_vertex = count;
      if (current == "face") n_face = count;
    } else if (tag == "property") {
      std::string type;
      ls >> type;
      if (current == "vertex") {
        std::string name;
        ls >> name;
        if (name == "x") x_index = static_cast<int>(vertex_types.size());
        if (name == "y") y_index = static_cast<int>(vertex_types.size());
        if (name == "z") z_index = static_cast<int>(vertex_types.size());
        vertex_types.push_back(type);
      } else if (current == "face" && type == "list") {
        ls >> face_count_type >> face_index_type;
      }
    }
  }
  if (n_vertex < 0 || n_face < 0) throw InputError(path, "header", "needs vertex and face elements");
  if (x_index < 0) throw InputError(path, "header", "vertex element has no x property");
  // Read as three numbers of one type side by side, as every exporter writes them.
  if (y_index != x_index + 1 || z_index != x_index + 2 || vertex_types[y_index] != vertex_types[x_index] ||
      vertex_types[z_index] != vertex_types[x_index])
    throw InputError(path, "header", "vertex properties x, y, z must follow one another with one type");
  std::size_t pos = bytes.find('\n', header_end);
  pos = pos == std::string::npos ? bytes.size() : pos + 1;
  TriangleMesh m;
  if (format == "ascii") {
    std::istringstream body(bytes.substr(pos));
    for (long i = 0; i < n_vertex; ++i) {
      std::vector<double> values(vertex_types.size());
      for (double& v : values)
        if (!(body >> v)) throw InputError(path, "vertex " + std::to_string(i), "truncated or not a number");
      m.vertices.emplace_back(values[x_index], values[x_index + 1], values[x_index + 2]);
    }
    for (long i = 0; i < n_face; ++i) {
      long count = 0;
      if (!(body >> count) || count < 3 || count > 64)
        throw InputError(path, "face " + std::to_string(i), "truncated or bad vertex count");
      std::vector<long> poly(count);
      for (long& idx : poly)
        if (!(body >> idx)) throw InputError(path, "face " + std::to_string(i), "truncated");
      addFan(m, poly, path, "face " + std::to_string(i));
    }
    return m;
  }
  if (format != "binary_little_endian") throw InputError(path, "format", "unsupported PLY format '" + format + "'");
  auto size_of = [&](const std::string& t) -> std::size_t {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
    if (t == "double" || t == "float64") return 8;
    throw InputError(path, "header", "unknown property type '" + t + "'");
  };
  auto read_number = [&](const char* p, const std::string& t) -> double {
    if (t == "float" || t == "float32") { float f; std::memcpy(&f, p, 4); return f; }
    if (t == "double" || t == "float64") { double d; std::memcpy(&d, p, 8); return d; }
    if (size_of(t) == 1) return t[0] == 'u' ? static_cast<std::uint8_t>(*p) : static_cast<std::int8_t>(*p);
    if (size_of(t) == 2) { std::int16_t s; std::memcpy(&s, p, 2); return t[0] == 'u' ? static_cast<std::uint16_t>(s) : s; }
    std::int32_t s; std::memcpy(&s, p, 4); return t[0] == 'u' ? static_cast<std::uint32_t>(s) : s;
  };
  std::size_t stride = 0, x_offset = 0;
  for (std::size_t k = 0; k < vertex_types.size(); ++k) {
    if (static_cast<int>(k) == x_index) x_offset = stride;
    stride += size_of(vertex_types[k]);
  }
  if (static_cast<std::size_t>(n_vertex) > (bytes.size() - pos) / std::max<std::size_t>(stride, 1))
    throw InputError(path, "vertex", "file truncated: header says " + std::to_string(n_vertex) + " vertices");
  const std::string& xt = vertex_types[x_index];
  for (long i = 0; i < n_vertex; ++i, pos += stride) {
    const char* p = bytes.data() + pos + x_offset;
    m.vertices.emplace_back(read_number(p, xt), read_number(p + size_of(xt), xt), read_number(p + 2 * size_of(xt), xt));
  }
  if (face_count_type.empty()) throw InputError(path, "header", "face element has no vertex list");
  const std::size_t cs = size_of(face_count_type), is = size_of(face_index_type);
  for (long i = 0; i < n_face; ++i) {
    const std::string where = "face " + std::to_string(i);
    if (pos + cs > bytes.size()) throw InputError(path, where, "file truncated");
    const auto count = static_cast<long>(read_number(bytes.data() + pos, face_count_type));
    pos += cs;
    if (count < 3 || count > 64 || pos + count * is > bytes.size())
      throw InputError(path, where, "file truncated or bad vertex count");
    std::vector<long> poly(count);
    for (long& idx : poly) {
      idx = static_cast<long>(read_number(bytes.data() + pos, face_index_type));
      pos += is;
    }
    addFan(m, poly, path, where);
  }
  return m;
}

}  // namespace

TriangleMesh readMesh(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".obj" && ext != ".ply" && ext != ".stl")
    throw InputError(path, "", "unknown mesh format '" + ext + "' (expected .obj, .ply or .stl)");
  const std::string bytes = readWholeFile(path);
  if (bytes.empty()) throw InputError(path, "", "empty file");
  TriangleMesh m = ext == ".obj" ? readObj(path, bytes) : ext == ".ply" ? readPly(path, bytes) : readStl(path, bytes);
  validate(path, m);
  return m;
}

std::string encodePly(const TriangleMesh& mesh, double scale) {
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\nelement vertex " << mesh.vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << mesh.triangles.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : mesh.vertices) out << v.x() * scale << ' ' << v.y() * scale << ' ' << v.z() * scale << '\n';
  for (const auto& t : mesh.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return out.str();
}

}  // namespace pilepick
