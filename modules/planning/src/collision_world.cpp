#include "pilepick/planning/collision_world.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <octomap/OcTree.h>

namespace pilepick {
namespace {

fcl::Transform3d transformOf(const OrientedBox& box) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = box.rotation.normalized().toRotationMatrix();
  tf.translation() = box.center;
  return tf;
}

// OccupancyMap hands its obstacles over as .bt bytes; the tree is read from the data part,
// past the text header (OctoMap's own header reader insists on a file or a stream it owns).
std::shared_ptr<fcl::OcTree<double>> octreeOf(const std::string& bytes, double resolution, double* top = nullptr) {
  const std::string marker = "\ndata\n";
  const std::size_t at = bytes.find(marker);
  if (at == std::string::npos) throw std::runtime_error("planning: the occupancy's tree has no data section");
  auto tree = std::make_shared<octomap::OcTree>(resolution);
  std::istringstream data(bytes.substr(at + marker.size()), std::ios::binary);
  tree->readBinaryData(data);
  if (tree->size() == 0) return nullptr;  // nothing is an obstacle
  if (top) {
    double x, y, z;
    tree->getMetricMax(x, y, z);
    *top = z;
  }
  return std::make_shared<fcl::OcTree<double>>(std::shared_ptr<const octomap::OcTree>(tree));
}

bool touches(const fcl::CollisionGeometryd& a, const fcl::Transform3d& ta, const fcl::CollisionGeometryd& b,
             const fcl::Transform3d& tb) {
  fcl::CollisionRequestd request;  // one contact is enough to know
  fcl::CollisionResultd result;
  return fcl::collide(&a, ta, &b, tb, request, result) > 0;
}

}  // namespace

struct CollisionWorld::Impl {
  PlanningScene scene;
  int target = -1;
  std::shared_ptr<fcl::OcTree<double>> all, all_but_target;
  struct Solid {
    std::string name;
    fcl::Boxd shape;
    fcl::Transform3d tf;
  };
  std::vector<Solid> fixtures;
  double top = -std::numeric_limits<double>::infinity();
  mutable std::atomic<long> checks{0};

  static OrientedBox padded(const OrientedBox& b, double padding) {
    OrientedBox p = b;
    p.size += Eigen::Vector3d::Constant(2 * padding);
    return p;
  }
  const fcl::OcTree<double>* tree(Obstacles which) const {
    return which == Obstacles::All ? all.get() : which == Obstacles::AllButTarget ? all_but_target.get() : nullptr;
  }
};

CollisionWorld::CollisionWorld(const PlanningScene& scene, int target) : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.scene = scene;
  w.target = target;
  if (scene.occupancy) {
    const double res = scene.occupancy->resolution();
    const double free_above = scene.wall_top;
    w.all = octreeOf(scene.occupancy->obstacleTreeBytes(-1, free_above), res, &w.top);
    w.all_but_target = target >= 0 ? octreeOf(scene.occupancy->obstacleTreeBytes(target, free_above), res) : w.all;
  }
  for (const Fixture& f : scene.fixtures) {
    w.fixtures.push_back({f.name, fcl::Boxd(f.box.size), transformOf(f.box)});
  }
}

CollisionWorld::~CollisionWorld() = default;

bool CollisionWorld::collides(const std::vector<OrientedBox>& boxes, Obstacles which, double padding,
                              bool voxel_centres) const {
  const Impl& w = *impl_;
  ++w.checks;
  const fcl::OcTree<double>* tree = w.tree(which);
  for (const OrientedBox& b : boxes) {
    const OrientedBox p = Impl::padded(b, padding);
    const fcl::Boxd shape(p.size);
    const fcl::Transform3d tf = transformOf(p);
    for (const auto& f : w.fixtures)
      if (touches(shape, tf, f.shape, f.tf)) return true;
    if (voxel_centres && tree) {
      if (w.scene.occupancy->blockedBelow(p, which == Obstacles::AllButTarget ? w.target : -1, w.scene.wall_top))
        return true;
    } else if (tree && touches(*tree, fcl::Transform3d::Identity(), shape, tf)) {
      return true;
    }
  }
  return false;
}

std::vector<std::string> CollisionWorld::contacts(const std::vector<OrientedBox>& boxes, Obstacles which,
                                                  double padding) const {
  const Impl& w = *impl_;
  std::vector<std::string> fixtures, segments;
  bool unseen = false;
  std::vector<int> seen;
  for (const OrientedBox& b : boxes) {
    const OrientedBox p = Impl::padded(b, padding);
    const fcl::Boxd shape(p.size);
    const fcl::Transform3d tf = transformOf(p);
    for (const auto& f : w.fixtures)
      if (touches(shape, tf, f.shape, f.tf) &&
          std::find(fixtures.begin(), fixtures.end(), f.name) == fixtures.end())
        fixtures.push_back(f.name);
    const fcl::OcTree<double>* tree = w.tree(which);
    if (!tree || !touches(*tree, fcl::Transform3d::Identity(), shape, tf)) continue;
    // FCL says the box meets a voxel cube; the map names the voxels whose centres lie in
    // the box grown by half a voxel diagonal, which holds the centre of any cube it meets.
    const int ignore = which == Obstacles::AllButTarget ? w.target : -1;
    const double reach = 0.5 * std::sqrt(3.0) * w.scene.occupancy->resolution();
    const std::vector<int> who = w.scene.occupancy->occupants(Impl::padded(p, reach), ignore);
    if (who.empty()) unseen = true;
    for (int s : who)
      if (std::find(seen.begin(), seen.end(), s) == seen.end()) seen.push_back(s);
  }
  std::sort(seen.begin(), seen.end());
  for (int s : seen) {
    std::string name = "segment " + std::to_string(s);
    if (w.scene.segments && s < static_cast<int>(w.scene.segments->size())) name += " " + (*w.scene.segments)[s].class_name;
    segments.push_back(name);
  }
  if (unseen && segments.empty()) segments.push_back("the unseen part of the pile");
  fixtures.insert(fixtures.end(), segments.begin(), segments.end());
  return fixtures;
}

std::vector<int> CollisionWorld::objectsIn(const OrientedBox& box, double padding) const {
  ++impl_->checks;
  if (!impl_->scene.occupancy) return {};
  return impl_->scene.occupancy->occupants(Impl::padded(box, padding), impl_->target);
}

double CollisionWorld::obstacleTop() const { return impl_->top; }

long CollisionWorld::checks() const { return impl_->checks.load(); }

}  // namespace pilepick
