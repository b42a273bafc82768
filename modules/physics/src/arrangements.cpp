#include "pilepick/physics/arrangements.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "pilepick/core/mesh.h"
#include "pilepick/core/random.h"
#include "pilepick/scene/catalog.h"

namespace pilepick {
namespace {

constexpr double kGap = 0.003;  // between placed objects, and from the walls (m)
constexpr double kFit = 0.002;  // least room around what stands in a container (m)
constexpr double kMaxLean = 40 * M_PI / 180;  // steeper, a leaning object slides down the wall

using Box = Eigen::AlignedBox3d;

// A class's mesh measured for placing it: standing (local z up) about its own axis.
struct Shape {
  const ObjectClass* cls = nullptr;
  Eigen::Vector2d axis = Eigen::Vector2d::Zero();  // local xy of the standing axis
  double radius = 0;                               // farthest vertex from the axis
  double foot_radius = 0;                          // the same over its lowest 5 mm
  double height = 0;
  // Containers only: the cavity's radius at its floor and at its rim, the floor's height.
  double cavity_floor = 0, cavity_rim = 0, inner_floor = 0;
};

Shape measure(const ObjectClass& c) {
  Shape s;
  s.cls = &c;
  const Eigen::AlignedBox3f b = bounds(c.mesh);
  const double lo = b.min().z(), hi = b.max().z();
  s.height = hi - lo;
  // The rim's ring of vertices centres the axis (a mug's handle moves its bounding box).
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (const auto& v : c.mesh.vertices)
    if (v.z() > hi - 0.001) sum += v.head<2>().cast<double>(), ++n;
  s.axis = n > 0 ? Eigen::Vector2d(sum / n) : Eigen::Vector2d::Zero();
  const auto radial = [&](const Eigen::Vector3f& v) { return (v.head<2>().cast<double>() - s.axis).norm(); };
  for (const auto& v : c.mesh.vertices) {
    s.radius = std::max(s.radius, radial(v));
    if (v.z() < lo + 0.005) s.foot_radius = std::max(s.foot_radius, radial(v));
  }
  if (!c.concave) return s;
  // The rim's inner edge, then the cavity's floor: the highest vertex well inside the rim.
  s.cavity_rim = s.radius;
  for (const auto& v : c.mesh.vertices)
    if (v.z() > hi - 0.001) s.cavity_rim = std::min(s.cavity_rim, radial(v));
  s.inner_floor = lo;
  for (const auto& v : c.mesh.vertices)
    if (radial(v) < 0.5 * s.cavity_rim && v.z() < hi - 0.002) s.inner_floor = std::max(s.inner_floor, static_cast<double>(v.z()));
  s.cavity_floor = s.cavity_rim;
  for (const auto& v : c.mesh.vertices)
    if (v.z() > s.inner_floor + 0.002 && v.z() < s.inner_floor + 0.008 && radial(v) < s.cavity_rim + 1e-4)
      s.cavity_floor = std::min(s.cavity_floor, radial(v));
  return s;
}

// Its foot fits the cavity's floor and its widest part the rim; the same class would wedge
// wall in wall.
bool fitsIn(const Shape& content, const Shape& container) {
  return container.cls->concave && content.cls != container.cls && content.foot_radius <= container.cavity_floor - kFit &&
         content.radius <= container.cavity_rim - kFit;
}

class Placer {
public:
  Placer(const Bin& bin, std::uint64_t seed) : bin_(bin), rng_(seed) {}

  Rng& rng() { return rng_; }

  // The bin-frame bounds of class `c` at `local` (bin_T_object).
  static Box boundsAt(const ObjectClass& c, const Eigen::Isometry3d& local) {
    const Eigen::AlignedBox3f b = bounds(transformed(c.mesh, local));
    return Box(b.min().cast<double>(), b.max().cast<double>());
  }

  bool inside(const Box& b) const {
    const Eigen::Vector2d half = 0.5 * bin_.inner_size - Eigen::Vector2d::Constant(kGap);
    return b.min().z() >= 0 && b.min().x() >= -half.x() && b.max().x() <= half.x() && b.min().y() >= -half.y() &&
           b.max().y() <= half.y();
  }

  bool free(const Box& b) const {
    const Box grown(b.min() - Eigen::Vector3d::Constant(kGap), b.max() + Eigen::Vector3d::Constant(kGap));
    return inside(b) && std::none_of(taken_.begin(), taken_.end(), [&](const Box& t) { return t.intersects(grown); });
  }

  // A standing pose of `s` (turned by `turn` about its axis first) on the floor at a random
  // free spot, or nothing after 30 tries.
  std::optional<Eigen::Isometry3d> onFloor(const ObjectClass& c, const Eigen::Matrix3d& turn) {
    for (int attempt = 0; attempt < 30; ++attempt) {
      Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
      local.linear() = Eigen::AngleAxisd(rng_.uniform(0, 2 * M_PI), Eigen::Vector3d::UnitZ()).toRotationMatrix() * turn;
      const Box at0 = boundsAt(c, local);
      const Eigen::Vector2d half = 0.5 * bin_.inner_size - Eigen::Vector2d::Constant(kGap);
      const Eigen::Vector2d room = half - 0.5 * at0.sizes().head<2>();
      if (room.minCoeff() < 0) return std::nullopt;
      const Eigen::Vector2d centre(rng_.uniform(-room.x(), room.x()), rng_.uniform(-room.y(), room.y()));
      local.translation() = Eigen::Vector3d(centre.x() - at0.center().x(), centre.y() - at0.center().y(), 0.001 - at0.min().z());
      if (free(boundsAt(c, local))) return local;
    }
    return std::nullopt;
  }

  void take(const Box& b) { taken_.push_back(b); }

  SceneObject object(const ObjectClass& c, const Eigen::Isometry3d& local) const {
    SceneObject o;
    o.class_name = c.name;
    o.class_id = c.id;
    o.pose = bin_.pose * local;
    return o;
  }

private:
  const Bin& bin_;
  Rng rng_;
  std::vector<Box> taken_;
};

// The turn that lays a class on its largest face: its thinnest axis up.
Eigen::Matrix3d lyingFlat(const ObjectClass& c) {
  const Eigen::Vector3f size = bounds(c.mesh).sizes();
  int thin = 2;
  for (int k = 0; k < 2; ++k)
    if (size[k] < size[thin]) thin = k;
  if (thin == 0) return Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  if (thin == 1) return Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return Eigen::Matrix3d::Identity();
}

int countOf(double share, std::size_t n, Rng& rng) {
  const double want = share * static_cast<double>(n);
  const double whole = std::floor(want);
  return static_cast<int>(whole) + (rng.uniform() < want - whole ? 1 : 0);
}

}  // namespace

ArrangedPile arrange(const Bin& bin, const Catalog& catalog, const std::vector<std::string>& classes,
                     const Arrangements& shares, std::uint64_t seed) {
  ArrangedPile out;
  Placer place(bin, seed);
  Rng& rng = place.rng();
  std::vector<Shape> shapes;
  for (const std::string& name : classes) {
    const ObjectClass* c = catalog.find(name);
    if (!c) throw std::invalid_argument("arrange: unknown class " + name);
    shapes.push_back(measure(*c));
  }
  const std::size_t n = classes.size();
  std::vector<char> used(n, 0);
  std::vector<std::pair<std::size_t, SceneObject>> placed;  // by drawn index, so the order is the drawn one
  const auto put = [&](std::size_t i, const Eigen::Isometry3d& local) {
    used[i] = 1;
    placed.push_back({i, place.object(*shapes[i].cls, local)});
  };
  const Eigen::Matrix3d standing = Eigen::Matrix3d::Identity();

  // Nested pairs first: a container needs the most floor.
  for (int pair = 0, pairs = countOf(0.5 * shares.nested, n, rng); pair < pairs; ++pair) {
    bool done = false;
    for (std::size_t a = 0; a < n && !done; ++a) {
      if (used[a] || !shapes[a].cls->concave) continue;
      for (std::size_t b = 0; b < n && !done; ++b) {
        if (used[b] || b == a || !fitsIn(shapes[b], shapes[a])) continue;
        const std::optional<Eigen::Isometry3d> cup = place.onFloor(*shapes[a].cls, standing);
        if (!cup) break;
        // The content stands on the cavity's floor, on the container's axis, turned freely.
        Eigen::Isometry3d in = Eigen::Isometry3d::Identity();
        in.linear() = Eigen::AngleAxisd(rng.uniform(0, 2 * M_PI), Eigen::Vector3d::UnitZ()).toRotationMatrix();
        const Eigen::Vector3d axis = *cup * Eigen::Vector3d(shapes[a].axis.x(), shapes[a].axis.y(), shapes[a].inner_floor);
        const Eigen::Vector3d own = in.linear() * Eigen::Vector3d(shapes[b].axis.x(), shapes[b].axis.y(), 0);
        const double foot = bounds(shapes[b].cls->mesh).min().z();
        in.translation() = Eigen::Vector3d(axis.x() - own.x(), axis.y() - own.y(), axis.z() + 0.002 - foot);
        Box both = Placer::boundsAt(*shapes[a].cls, *cup);
        both.extend(Placer::boundsAt(*shapes[b].cls, in));
        if (!place.free(both)) continue;
        place.take(both);
        put(a, *cup);
        put(b, in);
        out.nested += 2;
        done = true;
      }
    }
  }
  // Stacked pairs: something lying flat on a flat box.
  for (int pair = 0, pairs = countOf(0.5 * shares.stacked, n, rng); pair < pairs; ++pair) {
    bool done = false;
    for (std::size_t a = 0; a < n && !done; ++a) {
      if (used[a] || shapes[a].cls->shape != "box") continue;
      const std::optional<Eigen::Isometry3d> base = place.onFloor(*shapes[a].cls, lyingFlat(*shapes[a].cls));
      if (!base) continue;
      const Box under = Placer::boundsAt(*shapes[a].cls, *base);
      for (std::size_t b = 0; b < n && !done; ++b) {
        if (used[b] || b == a) continue;
        Eigen::Isometry3d top = Eigen::Isometry3d::Identity();
        top.linear() = Eigen::AngleAxisd(rng.uniform(0, 2 * M_PI), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                       lyingFlat(*shapes[b].cls);
        const Box at0 = Placer::boundsAt(*shapes[b].cls, top);
        const Eigen::Vector2d shift(rng.uniform(-0.25, 0.25) * under.sizes().x(), rng.uniform(-0.25, 0.25) * under.sizes().y());
        top.translation() = Eigen::Vector3d(under.center().x() + shift.x() - at0.center().x(),
                                            under.center().y() + shift.y() - at0.center().y(),
                                            under.max().z() + 0.002 - at0.min().z());
        Box both = under;
        both.extend(Placer::boundsAt(*shapes[b].cls, top));
        if (!place.free(both)) continue;
        place.take(both);
        put(a, *base);
        put(b, top);
        out.stacked += 2;
        done = true;
      }
    }
  }
  // Leaning on a wall: a tall object tilted until its top meets the wall.
  for (int k = 0, count = countOf(shares.leaning, n, rng); k < count; ++k) {
    for (std::size_t a = 0; a < n; ++a) {
      if (used[a] || shapes[a].cls->concave || shapes[a].height < 0.1) continue;
      const int wall = static_cast<int>(rng.below(4));  // +x, -x, +y, -y
      const Eigen::Vector3d normal = wall < 2 ? Eigen::Vector3d((wall == 0 ? 1 : -1), 0, 0) : Eigen::Vector3d(0, (wall == 2 ? 1 : -1), 0);
      const Eigen::Vector3d along = Eigen::Vector3d::UnitZ().cross(normal);
      // Its thin side faces the wall, and it tilts past the angle at which it would stand
      // back up on its lower edge (tan = thickness / height): then it rests on the wall.
      const Eigen::Vector3f size = bounds(shapes[a].cls->mesh).sizes();
      const bool x_wall = wall < 2;
      const bool turn = x_wall ? size.x() > size.y() : size.y() > size.x();
      const double thickness = std::min(size.x(), size.y());
      // Its top must meet the wall below the rim, or it tips over the rim's edge, and no
      // steeper than 40 degrees, or it slides down the wall: in a 15 cm bin, cans and
      // short boxes lean, the tall ones do not.
      double tilt = std::atan(thickness / shapes[a].height) + rng.uniform(3, 8) * M_PI / 180;
      Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
      Box at0;
      for (;; tilt += M_PI / 180) {
        // Turned about the wall's tangent, the top moves towards the wall.
        local.linear() = Eigen::AngleAxisd(tilt, along).toRotationMatrix() *
                         Eigen::AngleAxisd(turn ? M_PI / 2 : 0.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        at0 = Placer::boundsAt(*shapes[a].cls, local);
        if (at0.sizes().z() <= bin.wall_height - 0.005 || tilt > kMaxLean) break;
      }
      if (tilt > kMaxLean) continue;
      const Eigen::Vector2d half = 0.5 * bin.inner_size - Eigen::Vector2d::Constant(kGap);
      const double to_wall = wall < 2 ? half.x() : half.y(), sideways = wall < 2 ? half.y() : half.x();
      const double extreme = std::max(normal.dot(at0.min()), normal.dot(at0.max()));
      const double room = sideways - 0.5 * std::abs(along.dot(at0.sizes()));
      if (room < 0) continue;
      Eigen::Vector3d t = normal * (to_wall - extreme) + along * (rng.uniform(-room, room) - along.dot(at0.center()));
      t.z() = 0.001 - at0.min().z();
      local.translation() = t;
      const Box b = Placer::boundsAt(*shapes[a].cls, local);
      if (!place.free(b)) continue;
      place.take(b);
      put(a, local);
      ++out.leaning;
      break;
    }
  }
  // Standing on the floor.
  for (int k = 0, count = countOf(shares.upright, n, rng); k < count; ++k) {
    for (std::size_t a = 0; a < n; ++a) {
      if (used[a]) continue;
      const std::optional<Eigen::Isometry3d> at = place.onFloor(*shapes[a].cls, standing);
      if (!at) continue;
      place.take(Placer::boundsAt(*shapes[a].cls, *at));
      put(a, *at);
      ++out.upright;
      break;
    }
  }
  std::stable_sort(placed.begin(), placed.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (auto& [i, o] : placed) out.placed.push_back(std::move(o));
  for (std::size_t i = 0; i < n; ++i)
    if (!used[i]) out.to_drop.push_back(classes[i]);
  return out;
}

DropReport dropArrangedPile(const Bin& bin, const Catalog& catalog, const std::vector<std::string>& classes,
                            const Arrangements& shares, std::uint64_t seed, ArrangedPile* arranged) {
  if (!shares.any()) {
    if (arranged) *arranged = ArrangedPile{{}, classes};
    return dropPile(bin, catalog, classes, seed);
  }
  // A generator of its own: the drop of a pile without arrangements stays what it was.
  const ArrangedPile placed = arrange(bin, catalog, classes, shares, seedFor(seed, 0xa44a));
  if (arranged) *arranged = placed;
  return dropPile(bin, catalog, placed.to_drop, seed, {}, placed.placed);
}

}  // namespace pilepick
