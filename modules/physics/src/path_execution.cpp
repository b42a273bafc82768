// The gripper moving through the pile: kinematic palm and fingers along a planned path, the
// grasped object attached to the tool, released at the drop-off.
#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <vector>

#include <LinearMath/btAabbUtil2.h>

#include "pile_world.h"

namespace pilepick {
namespace {

constexpr int kExecutionIterations = 60;
// The push force is averaged over this long (s): a contact's first impulse spikes, a
// squeeze against the wall lasts.
constexpr double kForceWindow = 0.1;

// The tool at fraction `s` of the motion from `a` to `b`: position lerped, rotation slerped.
Eigen::Isometry3d between(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  pose.translation() = (1 - s) * a.translation() + s * b.translation();
  return pose;
}

Eigen::Isometry3d poseOf(const OrientedBox& box) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = box.rotation.normalized().toRotationMatrix();
  pose.translation() = box.center;
  return pose;
}

// One kinematic box of the gripper. Its size is the palm's or a finger's, which do not change.
struct KinematicBox {
  btBoxShape shape;
  btDefaultMotionState motion;
  btRigidBody body;

  KinematicBox(const OrientedBox& box, double friction)
      : shape(btVector3(box.size.x() / 2, box.size.y() / 2, box.size.z() / 2)),
        motion(bt(poseOf(box))),
        body(btRigidBody::btRigidBodyConstructionInfo(0, &motion, &shape)) {
    shape.setMargin(kMargin);
    body.setFriction(friction);
    body.setCollisionFlags(body.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    body.setActivationState(DISABLE_DEACTIVATION);
  }
  void moveTo(const OrientedBox& box) { motion.setWorldTransform(bt(poseOf(box))); }
  // Put there with no step to follow: Bullet must not see the jump as a velocity later.
  void place(const OrientedBox& box) {
    moveTo(box);
    body.setWorldTransform(bt(poseOf(box)));
    body.setInterpolationWorldTransform(body.getWorldTransform());
  }
};

// The world-axis box around an oriented box, grown by `margin`.
void aabbOf(const OrientedBox& box, double margin, btVector3& lo, btVector3& hi) {
  const Eigen::Vector3d half = box.rotation.normalized().toRotationMatrix().cwiseAbs() * (0.5 * box.size) +
                               Eigen::Vector3d::Constant(margin);
  lo = bt(Eigen::Vector3d(box.center - half));
  hi = bt(Eigen::Vector3d(box.center + half));
}

// A stopped sweep's tool rises at this speed (m/s), the contact speed of configs/planner.yaml.
constexpr double kRetreatSpeed = 0.05;

// Within this of any movable body (m), the gripper's motion is simulated step by step.
constexpr double kNearBody = 0.02;

// The force (N) the pile's movable bodies press on the gripper's parts with, over the last step.
double pushForce(btDiscreteDynamicsWorld& world, const std::vector<std::unique_ptr<KinematicBox>>& parts, double dt) {
  double impulse = 0;
  btDispatcher& dispatcher = *world.getDispatcher();
  for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold& contact = *dispatcher.getManifoldByIndexInternal(i);
    const btCollisionObject *a = contact.getBody0(), *b = contact.getBody1();
    const auto isPart = [&](const btCollisionObject* o) {
      return std::any_of(parts.begin(), parts.end(), [&](const auto& p) { return &p->body == o; });
    };
    const btCollisionObject* other = isPart(a) ? b : isPart(b) ? a : nullptr;
    if (!other || other->isStaticOrKinematicObject()) continue;
    for (int k = 0; k < contact.getNumContacts(); ++k) impulse += contact.getContactPoint(k).getAppliedImpulse();
  }
  return impulse / dt;
}

// How a motion is guarded: not at all, a push stopped by the whole force, a drag's way down
// stopped on the top it presses, a drag's line held at its press force and stopped sideways.
enum class Guard { None, Push, DragDown, DragLine };

// A drag's fingertips: the lowest this much of the closed fingers (m), as a body of this
// mass (kg) that the arm's force control presses down.
constexpr double kPadHeight = 0.01;
constexpr double kPadMass = 2.0;

// The closed fingertips of a drag as a dynamic body without gravity or rotation: the arm
// presses it down with drag_force and sets its horizontal velocity every step, so it
// presses with that force and no more, which a kinematic body pressed into a top does not.
struct DragPad {
  btBoxShape shape;
  btDefaultMotionState motion;
  btRigidBody body;

  DragPad(const GripperModel& g, const Eigen::Isometry3d& tcp, double friction)
      : shape(btVector3(g.finger_thickness, 0.5 * g.finger_width, 0.5 * kPadHeight)),
        motion(bt(padPose(tcp))),
        body(btRigidBody::btRigidBodyConstructionInfo(kPadMass, &motion, &shape, inertia(shape))) {
    shape.setMargin(kMargin);
    body.setFriction(friction);
    body.setFlags(body.getFlags() | BT_DISABLE_WORLD_GRAVITY);
    body.setAngularFactor(0);
    body.setActivationState(DISABLE_DEACTIVATION);
  }
  // The pad's centre lies kPadHeight / 2 behind the fingertips, along the tool axis.
  static Eigen::Isometry3d padPose(const Eigen::Isometry3d& tcp) {
    Eigen::Isometry3d pose = tcp;
    pose.translation() -= tcp.linear().col(2) * (0.5 * kPadHeight);
    return pose;
  }
  Eigen::Isometry3d tcp() const {
    const Eigen::Isometry3d pose = eig(body.getWorldTransform());
    Eigen::Isometry3d t = pose;
    t.translation() += pose.linear().col(2) * (0.5 * kPadHeight);
    return t;
  }
  static btVector3 inertia(btBoxShape& shape) {
    btVector3 i;
    shape.calculateLocalInertia(kPadMass, i);
    return i;
  }
};

// The horizontal force (N) on the pad over the last step, from anything but the gripper.
double sidewaysForce(btDiscreteDynamicsWorld& world, const btRigidBody& pad, double dt) {
  double f = 0;
  btDispatcher& dispatcher = *world.getDispatcher();
  for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold& contact = *dispatcher.getManifoldByIndexInternal(i);
    if (contact.getBody0() != &pad && contact.getBody1() != &pad) continue;
    for (int k = 0; k < contact.getNumContacts(); ++k) {
      const btManifoldPoint& point = contact.getContactPoint(k);
      f += point.getAppliedImpulse() * std::hypot(point.m_normalWorldOnB.x(), point.m_normalWorldOnB.y()) / dt;
    }
  }
  return f;
}

}  // namespace

ExecutionReport PileSimulator::execute(const Path& path, const GripperModel& gripper, int grasped) {
  const std::vector<Waypoint>& w = path.waypoints;
  if (w.size() < 2) throw std::invalid_argument("execute: a path needs two waypoints");
  for (std::size_t k = 1; k < w.size(); ++k)
    if (!(w[k].time >= w[k - 1].time)) throw std::invalid_argument("execute: waypoint times must not go back");
  if (grasped >= static_cast<int>(impl_->bodies.size())) throw std::out_of_range("execute: no such body");
  Impl& m = *impl_;
  const double dt = m.config.time_step;

  std::vector<std::unique_ptr<KinematicBox>> parts;
  // More solver iterations while the gripper moves: a woken stack otherwise creeps by
  // centimetres over a path's seconds, which would count as pushing it. Piles are dropped
  // with the default, so they stay what they were.
  btContactSolverInfo& solver = m.world->getSolverInfo();
  const int iterations = solver.m_numIterations;
  solver.m_numIterations = kExecutionIterations;
  // Nothing is woken: a settled pile sleeps, and Bullet wakes what the gripper (always
  // active) touches; waking everything would let a pile's slow creep count as disturbance.
  // A sweep pushes with the closed jaws; a grasp brings the tool its path was planned for.
  const Tool tool = path.action == ActionKind::Grasp ? path.tool : Tool::Jaws;
  for (const OrientedBox& box : gripper.boxes(w.front().pose, w.front().opening, tool)) {
    parts.push_back(std::make_unique<KinematicBox>(box, m.config.friction));
    m.world->addRigidBody(&parts.back()->body);
  }

  ExecutionReport report;
  // A grasp that will not hold closes on nothing: the jaws stay as open as they came down,
  // instead of squeezing what lies between them with a kinematic body's unbounded force.
  double widest = 0;
  const bool closes = grasped >= 0 || path.action != ActionKind::Grasp;
  btRigidBody* held = nullptr;
  Eigen::Isometry3d tool_T_held = Eigen::Isometry3d::Identity();
  // Where the tool is; a guarded sweep that stops leaves it short of its waypoint.
  Eigen::Isometry3d at = w.front().pose;
  double at_opening = w.front().opening;
  // No movable body awake, and none within kNearBody of the gripper or what it holds.
  const auto quiet = [&](const std::vector<OrientedBox>& boxes, const btRigidBody* holding, const Eigen::Isometry3d& held_pose) {
    std::vector<std::pair<btVector3, btVector3>> tool;
    for (const OrientedBox& box : boxes) {
      btVector3 lo, hi;
      aabbOf(box, kNearBody, lo, hi);
      tool.emplace_back(lo, hi);
    }
    if (holding) {
      btVector3 lo, hi;
      holding->getCollisionShape()->getAabb(bt(held_pose), lo, hi);
      tool.emplace_back(lo - btVector3(kNearBody, kNearBody, kNearBody), hi + btVector3(kNearBody, kNearBody, kNearBody));
    }
    for (const auto& b : m.bodies) {
      const btRigidBody* body = b->body.get();
      if (body == holding) continue;
      if (body->isActive()) return false;
      btVector3 lo, hi;
      body->getAabb(lo, hi);
      for (const auto& [tlo, thi] : tool)
        if (TestAabbAgainstAabb2(lo, hi, tlo, thi)) return false;
    }
    return true;
  };
  const std::size_t window = static_cast<std::size_t>(std::max(1.0, std::ceil(kForceWindow / dt)));
  std::deque<double> forces;
  double force_sum = 0;
  // The last step's force averaged over the window; the peak of the averages is reported.
  const auto averaged = [&](double force) {
    forces.push_back(force);
    force_sum += force;
    if (forces.size() > window) {
      force_sum -= forces.front();
      forces.pop_front();
    }
    const double mean = force_sum / static_cast<double>(window);
    report.peak_push_force = std::max(report.peak_push_force, mean);
    return mean;
  };
  const auto moveTo = [&](const Eigen::Isometry3d& to, double to_opening, double seconds, Guard guard) {
    const bool guarded = guard != Guard::None;
    const Eigen::Isometry3d from = at;
    const double from_opening = at_opening;
    const int steps = std::max(1, static_cast<int>(std::ceil(seconds / dt)));
    for (int i = 1; i <= steps; ++i) {
      const double s = static_cast<double>(i) / steps;
      const Eigen::Isometry3d tcp = between(from, to, s);
      double opening = (1 - s) * from_opening + s * to_opening;
      widest = std::max(widest, opening);
      if (!closes) opening = widest;
      const std::vector<OrientedBox> boxes = gripper.boxes(tcp, opening, tool);
      // A gripper far from a pile at rest moves nothing: it is put where it goes without a
      // step, which is most of a path's time and changes no body.
      if (!guarded && quiet(boxes, held, held ? tcp * tool_T_held : Eigen::Isometry3d::Identity())) {
        for (std::size_t p = 0; p < parts.size(); ++p) parts[p]->place(boxes[p]);
        if (held) {
          held->getMotionState()->setWorldTransform(bt(tcp * tool_T_held));
          held->setWorldTransform(bt(tcp * tool_T_held));
          held->setInterpolationWorldTransform(held->getWorldTransform());
        }
        report.simulated_time += dt;
        at = tcp;
        at_opening = opening;
        continue;
      }
      for (std::size_t p = 0; p < parts.size(); ++p) parts[p]->moveTo(boxes[p]);
      if (held) held->getMotionState()->setWorldTransform(bt(tcp * tool_T_held));
      m.stepOnce();
      report.simulated_time += dt;
      at = tcp;
      at_opening = opening;
      if (guarded) {
        if (averaged(pushForce(*m.world, parts, dt)) > (guard == Guard::DragDown ? gripper.drag_force : gripper.max_push_force))
          return false;
      }
    }
    return true;
  };
  // A drag's line: the pad at the fingertips carries the press, the rest of the gripper
  // follows it a pad's height higher; the line stops where the pile resists it sideways.
  const auto dragAlong = [&](const Eigen::Isometry3d& to, double seconds) {
    DragPad pad(gripper, at, m.config.friction);
    m.world->addRigidBody(&pad.body);
    for (auto& part : parts) pad.body.setIgnoreCollisionCheck(&part->body, true);
    const int steps = std::max(1, static_cast<int>(std::ceil(seconds / dt)));
    const Eigen::Vector3d velocity = (to.translation() - at.translation()) / (steps * dt);
    const Eigen::Matrix3d rotation = at.linear();
    bool stopped = false;
    for (int i = 1; i <= steps && !stopped; ++i) {
      const double sink = std::clamp(static_cast<double>(pad.body.getLinearVelocity().z()), -kRetreatSpeed, kRetreatSpeed);
      pad.body.setLinearVelocity(btVector3(velocity.x(), velocity.y(), sink));
      pad.body.applyCentralForce(btVector3(0, 0, -gripper.drag_force));
      Eigen::Isometry3d above = pad.tcp();
      above.linear() = rotation;
      above.translation() -= rotation.col(2) * kPadHeight;
      const std::vector<OrientedBox> boxes = gripper.boxes(above, 0, tool);
      for (std::size_t p = 0; p < parts.size(); ++p) parts[p]->moveTo(boxes[p]);
      m.stepOnce();
      report.simulated_time += dt;
      stopped = averaged(sidewaysForce(*m.world, pad.body, dt) + pushForce(*m.world, parts, dt)) > gripper.max_push_force;
    }
    // The tool goes on from where its kinematic parts are, not down onto the pressed top.
    at = pad.tcp();
    at.linear() = rotation;
    at.translation() -= rotation.col(2) * kPadHeight;
    at_opening = 0;
    m.world->removeRigidBody(&pad.body);
    return !stopped;
  };
  double sweep_floor = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < w.size(); ++k) {
    const Waypoint &a = w[k - 1], &b = w[k];
    if (b.holding && !held && grasped >= 0) {
      // The jaws close on it: from now on it moves as the tool does, and nothing it touches
      // moves it (a kinematic body), while what rests on it is carried or slides off.
      held = m.bodies[static_cast<std::size_t>(grasped)]->body.get();
      tool_T_held = at.inverse() * eig(held->getWorldTransform());
      m.world->removeRigidBody(held);
      held->setMassProps(0, btVector3(0, 0, 0));
      held->setCollisionFlags(held->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
      held->setActivationState(DISABLE_DEACTIVATION);
      held->setLinearVelocity(btVector3(0, 0, 0));
      held->setAngularVelocity(btVector3(0, 0, 0));
      m.world->addRigidBody(held);
      report.attached = true;
    }
    // A sweep's way down is guarded too: it may come down beside what it pushes onto an
    // unseen part of the pile. Stopped there, the sweep goes on at the height of the contact.
    // A drag comes down until it presses the top, then holds that press along its line.
    const bool descent = path.action == ActionKind::Sweep && b.kind == WaypointKind::Approach;
    const Guard guard = b.kind == WaypointKind::Sweep ? (path.drag ? Guard::DragLine : Guard::Push)
                        : descent                   ? (path.drag ? Guard::DragDown : Guard::Push)
                                                    : Guard::None;
    Eigen::Isometry3d to = b.pose;
    if (b.kind == WaypointKind::Sweep) to.translation().z() = std::max(to.translation().z(), sweep_floor);
    const bool done = guard == Guard::DragLine ? dragAlong(to, b.time - a.time) : moveTo(to, b.opening, b.time - a.time, guard);
    if (done || guard == Guard::None) continue;
    if (descent) {
      sweep_floor = at.translation().z();
      report.push_stopped = !path.drag;  // a drag is meant to stop on the top it presses
      forces.clear();
      force_sum = 0;
      continue;
    }
    // The pile pushed back too hard: the rest of the sweep is left out, and the tool goes
    // straight up to the height of the waypoint after it before going on.
    report.push_stopped = true;
    while (k + 1 < w.size() && w[k + 1].kind == WaypointKind::Sweep) ++k;
    if (k + 1 >= w.size()) break;
    Eigen::Isometry3d up = at;
    up.translation().z() = std::max(at.translation().z(), w[k + 1].pose.translation().z());
    const double rise = up.translation().z() - at.translation().z();
    moveTo(up, at_opening, rise / kRetreatSpeed + dt, Guard::None);
  }
  for (auto& part : parts) m.world->removeRigidBody(&part->body);
  if (held) {
    // Released over the drop-off: out of the bin, out of the world.
    const std::size_t index = static_cast<std::size_t>(grasped);
    SceneObject taken = m.bodies[index]->object;
    btTransform t;
    m.bodies[index]->motion->getWorldTransform(t);
    taken.pose = eig(t);
    report.removed = taken;
    m.world->removeRigidBody(held);
    m.bodies.erase(m.bodies.begin() + static_cast<long>(index));
  }
  report.settle = settle();
  solver.m_numIterations = iterations;
  return report;
}

}  // namespace pilepick
