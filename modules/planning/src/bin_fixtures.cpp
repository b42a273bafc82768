#include "pilepick/planning/planning_scene.h"

#include <algorithm>
#include <limits>

namespace pilepick {

std::vector<Fixture> binFixtures(const Bin& bin) {
  const double hx = 0.5 * bin.inner_size.x(), hy = 0.5 * bin.inner_size.y();
  const double t = bin.wall_thickness, h = bin.wall_height;
  const Eigen::Quaterniond r(bin.pose.linear());
  const auto fixture = [&](std::string name, const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
    Fixture f{std::move(name), {}};
    f.box.center = bin.pose * centre;
    f.box.size = size;
    f.box.rotation = r;
    return f;
  };
  // As the renderer and the simulator build the bin: the floor slab under z = 0, walls
  // standing on it outside the inner floor, the table's top under the floor slab.
  std::vector<Fixture> out{
      fixture("bin floor", {0, 0, -0.5 * t}, {2 * hx + 2 * t, 2 * hy + 2 * t, t}),
      fixture("bin wall +x", {hx + 0.5 * t, 0, 0.5 * h}, {t, 2 * hy + 2 * t, h}),
      fixture("bin wall -x", {-hx - 0.5 * t, 0, 0.5 * h}, {t, 2 * hy + 2 * t, h}),
      fixture("bin wall +y", {0, hy + 0.5 * t, 0.5 * h}, {2 * hx, t, h}),
      fixture("bin wall -y", {0, -hy - 0.5 * t, 0.5 * h}, {2 * hx, t, h}),
  };
  if (bin.table_size.x() > 0 && bin.table_size.y() > 0) {
    const double thick = 0.02;
    out.push_back(fixture("table", {0, 0, -t - 0.5 * thick}, {bin.table_size.x(), bin.table_size.y(), thick}));
  }
  return out;
}

double wallTop(const Bin& bin) {
  double top = -std::numeric_limits<double>::infinity();
  for (const double x : {-0.5, 0.5})
    for (const double y : {-0.5, 0.5})
      top = std::max(top, (bin.pose * Eigen::Vector3d(x * bin.inner_size.x(), y * bin.inner_size.y(), bin.wall_height)).z());
  return top;
}

}  // namespace pilepick
