#pragma once
// Internal to the physics module: the Bullet world behind PileSimulator, shared by the file
// that drops and settles piles and the one that moves the gripper through them.
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "pilepick/physics/pile_simulator.h"
#include "pilepick/scene/catalog.h"

namespace pilepick {
namespace physics_detail {

inline constexpr double kMargin = 0.001;  // collision margin (m): small, so piles rest true

inline btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline btTransform bt(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), bt(Eigen::Vector3d(pose.translation())));
}

inline Eigen::Isometry3d eig(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  pose.translation() = eig(t.getOrigin());
  return pose;
}

// A convex hull of points (object frame, scaled), with its interior points dropped.
inline std::unique_ptr<btConvexHullShape> hull(const std::vector<Eigen::Vector3f>& points, double scale) {
  auto shape = std::make_unique<btConvexHullShape>();
  for (const auto& p : points) shape->addPoint(btVector3(p.x() * scale, p.y() * scale, p.z() * scale), false);
  shape->recalcLocalAabb();
  shape->optimizeConvexHull();
  shape->setMargin(kMargin);
  return shape;
}

}  // namespace physics_detail

using physics_detail::bt;
using physics_detail::eig;
using physics_detail::hull;
using physics_detail::kMargin;

struct PileSimulator::Impl {
  struct Body {
    SceneObject object;
    std::vector<std::unique_ptr<btCollisionShape>> shapes;  // [0] is the body's shape
    std::unique_ptr<btDefaultMotionState> motion;
    std::unique_ptr<btRigidBody> body;
  };

  const Catalog& catalog;
  Bin bin;
  PhysicsConfig config;
  std::unique_ptr<btDefaultCollisionConfiguration> collision = std::make_unique<btDefaultCollisionConfiguration>();
  std::unique_ptr<btCollisionDispatcher> dispatcher = std::make_unique<btCollisionDispatcher>(collision.get());
  std::unique_ptr<btDbvtBroadphase> broadphase = std::make_unique<btDbvtBroadphase>();
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  std::unique_ptr<btDiscreteDynamicsWorld> world =
      std::make_unique<btDiscreteDynamicsWorld>(dispatcher.get(), broadphase.get(), solver.get(), collision.get());
  Body bin_body;
  std::vector<std::unique_ptr<Body>> bodies;

  Impl(const Bin& b, const Catalog& c, const PhysicsConfig& cfg) : catalog(c), bin(b), config(cfg) {
    world->setGravity(btVector3(0, 0, -9.81));
    // The bin: floor and walls as boxes, and the table as a plane that catches what
    // falls out, all static.
    auto compound = std::make_unique<btCompoundShape>();
    const double ix = bin.inner_size.x(), iy = bin.inner_size.y(), t = bin.wall_thickness, h = bin.wall_height;
    auto add_box = [&](double sx, double sy, double sz, double x, double y, double z) {
      auto box = std::make_unique<btBoxShape>(btVector3(sx / 2, sy / 2, sz / 2));
      box->setMargin(kMargin);
      compound->addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(x, y, z)), box.get());
      bin_body.shapes.push_back(std::move(box));
    };
    add_box(ix + 2 * t, iy + 2 * t, t, 0, 0, -t / 2);
    add_box(t, iy + 2 * t, h, -(ix + t) / 2, 0, h / 2);
    add_box(t, iy + 2 * t, h, (ix + t) / 2, 0, h / 2);
    add_box(ix, t, h, 0, -(iy + t) / 2, h / 2);
    add_box(ix, t, h, 0, (iy + t) / 2, h / 2);
    auto plane = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), -t);
    compound->addChildShape(btTransform::getIdentity(), plane.get());
    bin_body.shapes.push_back(std::move(plane));
    bin_body.motion = std::make_unique<btDefaultMotionState>(bt(bin.pose));
    btRigidBody::btRigidBodyConstructionInfo info(0, bin_body.motion.get(), compound.get());
    info.m_friction = config.friction;
    info.m_restitution = config.restitution;
    bin_body.body = std::make_unique<btRigidBody>(info);
    bin_body.shapes.insert(bin_body.shapes.begin(), std::move(compound));
    world->addRigidBody(bin_body.body.get());
  }

  ~Impl() {
    for (auto& b : bodies) world->removeRigidBody(b->body.get());
    world->removeRigidBody(bin_body.body.get());
  }

  std::unique_ptr<Body> makeBody(const SceneObject& o) {
    const ObjectClass* cls = catalog.find(o.class_name);
    if (!cls) throw std::invalid_argument("PileSimulator: unknown class " + o.class_name);
    auto b = std::make_unique<Body>();
    b->object = o;
    const Eigen::Vector3f size = bounds(cls->mesh).sizes() * static_cast<float>(o.scale);
    if (cls->shape == "box") {
      b->shapes.push_back(std::make_unique<btBoxShape>(btVector3(size.x() / 2, size.y() / 2, size.z() / 2)));
      b->shapes.back()->setMargin(kMargin);
    } else if (cls->shape == "cylinder") {
      b->shapes.push_back(std::make_unique<btCylinderShapeZ>(btVector3(size.x() / 2, size.y() / 2, size.z() / 2)));
      b->shapes.back()->setMargin(kMargin);
    } else if (!cls->convex_parts.empty()) {
      auto compound = std::make_unique<btCompoundShape>();
      std::vector<std::unique_ptr<btCollisionShape>> children;
      for (const auto& part : cls->convex_parts) {
        children.push_back(hull(part, o.scale));
        compound->addChildShape(btTransform::getIdentity(), children.back().get());
      }
      b->shapes.push_back(std::move(compound));
      for (auto& c : children) b->shapes.push_back(std::move(c));
    } else {
      b->shapes.push_back(hull(cls->mesh.vertices, o.scale));
    }
    const double volume = std::abs(signedVolume(cls->mesh)) * std::pow(o.scale, 3);
    const double mass = std::max(0.02, config.density * volume);
    btVector3 inertia(0, 0, 0);
    b->shapes[0]->calculateLocalInertia(mass, inertia);
    b->motion = std::make_unique<btDefaultMotionState>(bt(o.pose));
    btRigidBody::btRigidBodyConstructionInfo info(mass, b->motion.get(), b->shapes[0].get(), inertia);
    info.m_friction = config.friction;
    info.m_restitution = config.restitution;
    info.m_rollingFriction = 0.002;  // so that cans come to rest instead of rolling on
    info.m_spinningFriction = 0.002;
    info.m_linearDamping = 0.1;
    info.m_angularDamping = 0.3;
    b->body = std::make_unique<btRigidBody>(info);
    // Continuous collision for fast small bodies, so that none passes through a wall.
    b->body->setCcdMotionThreshold(static_cast<btScalar>(size.minCoeff() / 2));
    b->body->setCcdSweptSphereRadius(static_cast<btScalar>(size.minCoeff() / 4));
    return b;
  }

  void wakeAll() {
    for (auto& b : bodies) b->body->activate(true);
  }

  std::vector<btTransform> poses() const {
    std::vector<btTransform> out;
    for (const auto& b : bodies) out.push_back(b->body->getWorldTransform());
    return out;
  }

  // At rest: no body moved more than rest_motion or turned more than rest_rotation
  // since `before`. Poses, unlike velocities, do not jitter with contact noise.
  bool stillSince(const std::vector<btTransform>& before) const {
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const btTransform& now = bodies[i]->body->getWorldTransform();
      if ((now.getOrigin() - before[i].getOrigin()).length() > config.rest_motion) return false;
      if (now.getRotation().angleShortestPath(before[i].getRotation()) > config.rest_rotation) return false;
    }
    return true;
  }

  void stepOnce() { world->stepSimulation(config.time_step, 0, config.time_step); }
};

}  // namespace pilepick
