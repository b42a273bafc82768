#include "pilepick/core/grasp_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "pilepick/core/mesh_sampling.h"

namespace pilepick {

namespace {

using Eigen::Vector3d;

Vector3d vertex(const TriangleMesh& m, std::uint32_t k) { return m.vertices[k].cast<double>(); }

// Generalised winding number (sum of signed solid angles / 4 pi): 1 inside a closed
// outward mesh, 0 outside, and it degrades gracefully for small holes, unlike ray parity.
double windingNumber(const TriangleMesh& mesh, const Vector3d& p) {
  double omega = 0;
  for (const auto& tri : mesh.triangles) {
    const Vector3d a = vertex(mesh, tri[0]) - p, b = vertex(mesh, tri[1]) - p, c = vertex(mesh, tri[2]) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    omega += 2 * std::atan2(num, den);
  }
  constexpr double kPi = 3.14159265358979323846;
  return omega / (4 * kPi);
}

Eigen::AlignedBox3d worldBounds(const OrientedBox& b) {
  Eigen::AlignedBox3d out;
  for (int k = 0; k < 8; ++k) {
    const Vector3d corner((k & 1 ? 0.5 : -0.5) * b.size.x(), (k & 2 ? 0.5 : -0.5) * b.size.y(),
                          (k & 4 ? 0.5 : -0.5) * b.size.z());
    out.extend(b.center + b.rotation * corner);
  }
  return out;
}

Eigen::AlignedBox3d toDouble(const Eigen::AlignedBox3f& b) {
  return b.isEmpty() ? Eigen::AlignedBox3d() : Eigen::AlignedBox3d(b.min().cast<double>(), b.max().cast<double>());
}

std::string cm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f cm", metres * 100);
  return buf;
}

void addReason(std::string& reason, const std::string& more) { reason += (reason.empty() ? "" : "; ") + more; }

}  // namespace

GraspCheck checkGrasp(const GraspCandidate& g, const GripperModel& gripper, int object,
                      const std::vector<TriangleMesh>& objects, const std::vector<TriangleMesh>& obstacles,
                      double spacing) {
  if (object < 0 || object >= static_cast<int>(objects.size()))
    throw std::out_of_range("checkGrasp: object " + std::to_string(object) + " out of range");
  if (!(spacing > 0)) throw std::invalid_argument("checkGrasp: spacing must be positive");
  GraspCheck out;
  const Eigen::Isometry3d& tcp = g.pose;
  const Eigen::Isometry3d local = tcp.inverse();
  const double half = 0.5 * g.opening;
  struct Part {
    const char* name;
    OrientedBox box;
  };
  const Part parts[3] = {{"+x finger", gripper.fingerBox(tcp, g.opening, +1)},
                         {"-x finger", gripper.fingerBox(tcp, g.opening, -1)},
                         {"palm", gripper.palmBox(tcp)}};
  Eigen::AlignedBox3d near;
  for (const Part& p : parts) near.extend(worldBounds(p.box));
  near.extend(near.min() - Vector3d::Constant(spacing));
  near.extend(near.max() + Vector3d::Constant(spacing));

  // Closing: the grasped object's samples in the slab the jaws sweep (finger width along
  // y, finger length along z), over the gap and the two fingers along x.
  std::vector<Vector3d> pts;
  sampleSurfaceNear(objects[object], spacing, near, pts);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vector3d& w : pts) {
    const Vector3d p = local * w;
    if (std::abs(p.y()) > 0.5 * gripper.finger_width || p.z() > 0 || p.z() < -gripper.finger_length) continue;
    if (std::abs(p.x()) > half + gripper.finger_thickness) continue;
    lo = std::min(lo, p.x());
    hi = std::max(hi, p.x());
    if (std::abs(p.x()) <= half) ++out.points_between;
  }
  out.extent = out.points_between > 0 ? hi - lo : 0;
  if (!(g.opening > 0) || g.opening > gripper.max_opening + 1e-9)
    addReason(out.reason, "opening: " + cm(g.opening) + " outside the gripper's 0 to " + cm(gripper.max_opening));
  else if (out.points_between == 0)
    addReason(out.reason, "closing: nothing of object " + std::to_string(object) + " between the jaws");
  else if (out.extent >= g.opening)
    addReason(out.reason, "closing: object " + std::to_string(object) + " spans " + cm(out.extent) +
                              " across the jaws, opening " + cm(g.opening));
  else
    out.closes = true;

  // Collision: other objects first, then obstacles, then the grasped object itself, so the
  // report names the most informative culprit.
  std::vector<int> order;
  for (int k = 0; k < static_cast<int>(objects.size()); ++k)
    if (k != object) order.push_back(k);
  for (int k = 0; k < static_cast<int>(obstacles.size()); ++k) order.push_back(-1 - k);
  order.push_back(object);
  for (int code : order) {
    const bool obstacle = code < 0;
    const TriangleMesh& mesh = obstacle ? obstacles[-1 - code] : objects[code];
    const Eigen::AlignedBox3d mb = toDouble(bounds(mesh));
    if (mb.isEmpty() || !mb.intersects(near)) continue;
    const std::string who = obstacle ? "obstacle " + std::to_string(-1 - code)
                            : code == object ? "the grasped object " + std::to_string(code)
                                             : "object " + std::to_string(code);
    const char* hit = nullptr;
    pts.clear();
    sampleSurfaceNear(mesh, spacing, near, pts);
    for (const Vector3d& w : pts) {
      for (const Part& p : parts)
        if (p.box.contains(w)) {
          hit = p.name;
          break;
        }
      if (hit) break;
    }
    std::string how = " hits ";
    // A part wholly inside an object leaves no surface sample in its box. Only objects
    // are closed solids; an open obstacle (a floor quad) has no inside to speak of.
    if (!hit && !obstacle)
      for (const Part& p : parts)
        if (mb.contains(p.box.center) && windingNumber(mesh, p.box.center) > 0.5) {
          hit = p.name;
          how = " is inside ";
          break;
        }
    if (hit) {
      out.collides = true;
      out.colliding_object = obstacle ? -2 : code;
      addReason(out.reason, std::string("collision: ") + hit + how + who);
      break;
    }
  }
  return out;
}

}  // namespace pilepick
