#include "pilepick/physics/pile_simulator.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "pile_world.h"
#include "pilepick/core/random.h"

namespace pilepick {

PileSimulator::PileSimulator(const Bin& bin, const Catalog& catalog, const PhysicsConfig& config)
    : impl_(std::make_unique<Impl>(bin, catalog, config)) {}

PileSimulator::~PileSimulator() = default;

std::size_t PileSimulator::add(const SceneObject& object) {
  impl_->bodies.push_back(impl_->makeBody(object));
  impl_->world->addRigidBody(impl_->bodies.back()->body.get());
  return impl_->bodies.size() - 1;
}

void PileSimulator::remove(std::size_t index) {
  if (index >= impl_->bodies.size()) throw std::out_of_range("PileSimulator::remove: no such body");
  impl_->world->removeRigidBody(impl_->bodies[index]->body.get());
  impl_->bodies.erase(impl_->bodies.begin() + static_cast<long>(index));
  impl_->wakeAll();  // what rested on the removed body must fall
}

void PileSimulator::step(double seconds) {
  const int n = static_cast<int>(std::lround(seconds / impl_->config.time_step));
  for (int i = 0; i < n; ++i) impl_->stepOnce();
}

SettleReport PileSimulator::settle() {
  SettleReport r;
  const PhysicsConfig& c = impl_->config;
  const int max_steps = static_cast<int>(std::lround(c.max_settle_time / c.time_step));
  const int window = std::max(1, static_cast<int>(std::lround(c.rest_duration / c.time_step)));
  std::vector<btTransform> before = impl_->poses();
  while (r.steps < max_steps && !r.at_rest) {
    for (int i = 0; i < window; ++i, ++r.steps) impl_->stepOnce();
    r.at_rest = impl_->stillSince(before);
    before = impl_->poses();
  }
  r.simulated_time = r.steps * c.time_step;
  return r;
}

SettleReport PileSimulator::sweep(const Eigen::Vector3d& start, const Eigen::Vector3d& end,
                                  const Eigen::Vector3d& size, double speed) {
  const Eigen::Vector3d along = end - start;
  const double length = along.norm();
  if (length < 1e-6 || speed <= 0) throw std::invalid_argument("sweep: empty path or non-positive speed");
  // The paddle faces the motion: its x along the sweep, z up.
  Eigen::Vector3d x = along / length;
  x.z() = 0;
  if (x.norm() < 1e-6) throw std::invalid_argument("sweep: the path must not be vertical");
  x.normalize();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = Eigen::Vector3d::UnitZ().cross(x);
  pose.linear().col(2) = Eigen::Vector3d::UnitZ();
  pose.translation() = start;
  btBoxShape paddle(btVector3(size.x() / 2, size.y() / 2, size.z() / 2));
  paddle.setMargin(kMargin);
  btDefaultMotionState motion(bt(pose));
  btRigidBody::btRigidBodyConstructionInfo info(0, &motion, &paddle);
  info.m_friction = impl_->config.friction;
  btRigidBody body(info);
  body.setCollisionFlags(body.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  body.setActivationState(DISABLE_DEACTIVATION);
  impl_->world->addRigidBody(&body);
  impl_->wakeAll();
  const double dt = impl_->config.time_step;
  const int steps = std::max(1, static_cast<int>(std::ceil(length / speed / dt)));
  for (int i = 1; i <= steps; ++i) {
    pose.translation() = start + along * (static_cast<double>(i) / steps);
    motion.setWorldTransform(bt(pose));
    impl_->stepOnce();
  }
  impl_->world->removeRigidBody(&body);
  impl_->wakeAll();
  return settle();
}

std::vector<SceneObject> PileSimulator::objects() const {
  std::vector<SceneObject> out;
  for (const auto& b : impl_->bodies) {
    SceneObject o = b->object;
    btTransform t;
    b->motion->getWorldTransform(t);
    o.pose = eig(t);
    out.push_back(o);
  }
  return out;
}

std::size_t PileSimulator::size() const { return impl_->bodies.size(); }

double PileSimulator::maxPenetration() const {
  impl_->world->performDiscreteCollisionDetection();
  double deepest = 0;
  btDispatcher* d = impl_->world->getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = d->getManifoldByIndexInternal(m);
    if (manifold->getBody0() == impl_->bin_body.body.get() || manifold->getBody1() == impl_->bin_body.body.get())
      continue;
    for (int k = 0; k < manifold->getNumContacts(); ++k)
      deepest = std::max(deepest, -static_cast<double>(manifold->getContactPoint(k).getDistance()));
  }
  return deepest;
}

std::vector<std::string> drawClasses(const std::vector<std::string>& pool, int count, std::uint64_t seed) {
  if (pool.empty()) throw std::invalid_argument("drawClasses: no classes to draw from");
  Rng rng(seedFor(seed, 1));
  std::vector<std::string> out;
  for (int i = 0; i < count; ++i) out.push_back(pool[rng.below(pool.size())]);
  return out;
}

DropReport dropPile(const Bin& bin, const Catalog& catalog, const std::vector<std::string>& classes,
                    std::uint64_t seed, const PhysicsConfig& config, const std::vector<SceneObject>& placed_first) {
  PileSimulator sim(bin, catalog, config);
  Rng rng(seedFor(seed, 2));
  DropReport report;
  struct Drop {
    std::string class_name;
    int attempt;
  };
  std::deque<Drop> pending;
  for (const auto& c : classes) pending.push_back({c, 0});
  std::vector<int> attempt_of;  // per body of `sim`
  for (const SceneObject& o : placed_first) {
    sim.add(o);
    attempt_of.push_back(0);
  }
  if (!placed_first.empty()) sim.step(config.batch_interval);
  do {
    std::vector<Eigen::AlignedBox3f> placed;  // bin frame
    for (const SceneObject& o : sim.objects())
      placed.push_back(bounds(transformed(objectMesh(o, catalog), bin.pose.inverse())));
    while (!pending.empty()) {
      // Release a batch above the pile, stacked so that no two start overlapping.
      double z = bin.wall_height;
      for (const Eigen::AlignedBox3f& box : placed) z = std::max(z, static_cast<double>(box.max().z()));
      z += 0.01;
      for (int k = 0; k < config.batch && !pending.empty(); ++k) {
        const Drop d = pending.front();
        pending.pop_front();
        const ObjectClass* cls = catalog.find(d.class_name);
        if (!cls) throw std::invalid_argument("dropPile: unknown class " + d.class_name);
        Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
        local.linear() = rng.rotation().toRotationMatrix();
        const Eigen::AlignedBox3f turned = bounds(transformed(cls->mesh, local));
        const Eigen::Vector2d half = turned.sizes().head<2>().cast<double>() / 2;
        const double mx = std::max(0.0, bin.inner_size.x() / 2 - half.x() - 0.003);
        const double my = std::max(0.0, bin.inner_size.y() / 2 - half.y() - 0.003);
        local.translation() = Eigen::Vector3d(rng.uniform(-mx, mx), rng.uniform(-my, my), z - turned.min().z());
        z += turned.sizes().z() + 0.005;
        SceneObject o;
        o.class_name = cls->name;
        o.class_id = cls->id;
        o.pose = bin.pose * local;
        sim.add(o);
        attempt_of.push_back(d.attempt);
        report.redropped += d.attempt > 0;
      }
      sim.step(config.batch_interval);
      placed.clear();
      for (const SceneObject& o : sim.objects())
        placed.push_back(bounds(transformed(objectMesh(o, catalog), bin.pose.inverse())));
    }
    report.settle = sim.settle();
    // Whatever left the bin is dropped again, up to max_redrops times, or reported lost.
    const std::vector<SceneObject> now = sim.objects();
    for (std::size_t i = now.size(); i-- > 0;) {
      if (insideBin(objectMesh(now[i], catalog), bin)) continue;
      if (attempt_of[i] < config.max_redrops)
        pending.push_back({now[i].class_name, attempt_of[i] + 1});
      else
        report.lost.push_back(now[i].class_name);
      sim.remove(i);
      attempt_of.erase(attempt_of.begin() + static_cast<long>(i));
    }
  } while (!pending.empty());
  report.objects = sim.objects();
  report.max_penetration = sim.maxPenetration();
  return report;
}

}  // namespace pilepick
