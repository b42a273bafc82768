#include "pilepick/core/grasp_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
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

std::string mm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", metres * 1000);
  return buf;
}

void addReason(std::string& reason, const std::string& more) { reason += (reason.empty() ? "" : "; ") + more; }

using Part = GripperModel::Part;

Eigen::AlignedBox3d around(const std::vector<Part>& parts, double margin) {
  Eigen::AlignedBox3d near;
  for (const Part& p : parts) near.extend(worldBounds(p.box));
  near.extend(near.min() - Vector3d::Constant(margin));
  near.extend(near.max() + Vector3d::Constant(margin));
  return near;
}

// The first of `parts` that meets a mesh other than `object` (objects, then obstacles), or,
// when `own_hit` says so, the grasped object itself; records it in `out`.
void checkCollisions(const std::vector<Part>& parts, const Eigen::AlignedBox3d& near, int object,
                     const std::vector<TriangleMesh>& objects, const std::vector<TriangleMesh>& obstacles, double spacing,
                     const std::function<const char*(const Vector3d&)>& own_hit, GraspCheck& out) {
  // Other objects first, then obstacles, then the grasped object itself, so the report
  // names the most informative culprit.
  std::vector<int> order;
  for (int k = 0; k < static_cast<int>(objects.size()); ++k)
    if (k != object) order.push_back(k);
  for (int k = 0; k < static_cast<int>(obstacles.size()); ++k) order.push_back(-1 - k);
  order.push_back(object);
  std::vector<Vector3d> pts;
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
      if (code == object) hit = own_hit(w);
      else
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
      return;
    }
  }
}

// The suction cup seals when every sector of its lip finds the grasped object's surface
// within `flatness` of where the lip first touches it: the approach goes on along the
// cup's axis until contact, so only the surface's shape under the lip matters, not its
// exact distance.
GraspCheck checkSuction(const GraspCandidate& g, const GripperModel& gripper, int object,
                        const std::vector<TriangleMesh>& objects, const std::vector<TriangleMesh>& obstacles,
                        double spacing) {
  GraspCheck out;
  const SuctionCup& cup = gripper.suction;
  if (!cup.present()) {
    out.reason = "tool: the hand has no suction cup";
    return out;
  }
  // How far along its axis the lip may meet the surface from where it was planned.
  const double travel = 0.5 * cup.reach;
  const double r = 0.5 * cup.diameter, lip_inner = 0.8 * r;
  Eigen::Isometry3d tcp = g.pose;
  std::vector<Part> parts = gripper.parts(tcp, 0, Tool::Suction);
  Eigen::AlignedBox3d near = around(parts, travel + spacing);
  std::vector<Vector3d> pts;
  sampleSurfaceNear(objects[object], spacing, near, pts);
  // The first contact: the nearest surface under the lip.
  const Eigen::Isometry3d local = tcp.inverse();
  double contact = std::numeric_limits<double>::infinity();
  std::vector<Vector3d> lip;
  for (const Vector3d& w : pts) {
    const Vector3d p = local * w;
    const double d = p.head<2>().norm();
    if (d < lip_inner || d > r || std::abs(p.z()) > travel) continue;
    lip.push_back(p);
    contact = std::min(contact, p.z());
  }
  out.points_between = static_cast<int>(lip.size());
  if (lip.empty()) {
    addReason(out.reason, "sealing: nothing of object " + std::to_string(object) + " under the lip within " + cm(travel));
  } else {
    std::vector<char> sealed(static_cast<std::size_t>(cup.lip_sectors), 0);
    constexpr double kTwoPi = 6.28318530717958647692;
    for (const Vector3d& p : lip)
      if (p.z() - contact <= cup.flatness) {
        const double a = std::atan2(p.y(), p.x()) + 0.5 * kTwoPi;
        sealed[std::min(static_cast<std::size_t>(a / kTwoPi * cup.lip_sectors), sealed.size() - 1)] = 1;
      }
    const auto open = std::count(sealed.begin(), sealed.end(), 0);
    if (open > 0)
      addReason(out.reason, "sealing: " + std::to_string(open) + " of " + std::to_string(cup.lip_sectors) +
                                " lip sectors lie more than " + mm(cup.flatness) + " off object " +
                                std::to_string(object) + "'s surface (curved, an edge, or too small)");
    else
      out.closes = true;
    tcp = tcp * Eigen::Translation3d(0, 0, contact);
    parts = gripper.parts(tcp, 0, Tool::Suction);
    near = around(parts, spacing);
  }
  // The grasped object may touch the lip but not fill the cup or meet the hand.
  const Eigen::Isometry3d at_contact = tcp.inverse();
  const OrientedBox& cup_box = parts.back().box;
  const auto own = [&](const Vector3d& w) -> const char* {
    for (std::size_t k = 0; k + 1 < parts.size(); ++k)
      if (parts[k].box.contains(w)) return parts[k].name;
    return cup_box.contains(w) && (at_contact * w).z() < -cup.flatness ? "suction cup" : nullptr;
  };
  checkCollisions(parts, near, object, objects, obstacles, spacing, own, out);
  return out;
}

}  // namespace

GraspCheck checkGrasp(const GraspCandidate& g, const GripperModel& gripper, int object,
                      const std::vector<TriangleMesh>& objects, const std::vector<TriangleMesh>& obstacles,
                      double spacing) {
  if (object < 0 || object >= static_cast<int>(objects.size()))
    throw std::out_of_range("checkGrasp: object " + std::to_string(object) + " out of range");
  if (!(spacing > 0)) throw std::invalid_argument("checkGrasp: spacing must be positive");
  if (g.tool == Tool::Suction) return checkSuction(g, gripper, object, objects, obstacles, spacing);
  GraspCheck out;
  const Eigen::Isometry3d& tcp = g.pose;
  const Eigen::Isometry3d local = tcp.inverse();
  const double half = 0.5 * g.opening;
  const std::vector<Part> parts = gripper.parts(tcp, g.opening, Tool::Jaws);
  const Eigen::AlignedBox3d near = around(parts, spacing);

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

  // The grasped object may lie between the jaws but not in a finger or the palm.
  const auto own = [&](const Vector3d& w) -> const char* {
    for (const Part& p : parts)
      if (p.box.contains(w)) return p.name;
    return nullptr;
  };
  checkCollisions(parts, near, object, objects, obstacles, spacing, own, out);
  return out;
}

}  // namespace pilepick
