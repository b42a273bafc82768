#include "pilepick/core/mesh.h"

#include <map>
#include <utility>

namespace pilepick {

void TriangleMesh::append(const TriangleMesh& other) {
  const auto offset = static_cast<std::uint32_t>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.emplace_back(t.array() + offset);
}

TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Isometry3d& pose, double scale) {
  TriangleMesh out;
  out.triangles = mesh.triangles;
  out.vertices.reserve(mesh.vertices.size());
  const Eigen::Isometry3f p = pose.cast<float>();
  const auto s = static_cast<float>(scale);
  for (const auto& v : mesh.vertices) out.vertices.push_back(p * (v * s));
  return out;
}

Eigen::AlignedBox3f bounds(const TriangleMesh& mesh) {
  Eigen::AlignedBox3f box;
  for (const auto& v : mesh.vertices) box.extend(v);
  return box;
}

bool isClosed(const TriangleMesh& mesh) {
  // Directed edge -> count; a closed oriented surface has each directed edge once
  // and its reverse once.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, n] : directed) {
    if (n != 1) return false;
    const auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end() || reverse->second != 1) return false;
  }
  return !mesh.triangles.empty();
}

double signedVolume(const TriangleMesh& mesh) {
  double v = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
    v += a.dot(b.cross(c));
  }
  return v / 6.0;
}

}  // namespace pilepick
