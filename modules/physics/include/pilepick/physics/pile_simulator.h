#pragma once
/// \file
/// \brief Physically plausible piles: objects dropped into the bin with Bullet and left
/// to settle, and the two ways the robot changes a pile (a pick and a sweep).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pilepick/core/gripper.h"
#include "pilepick/core/path.h"
#include "pilepick/scene/scene.h"

namespace pilepick {

class Catalog;

/// \brief Simulation settings; the defaults suit household items in the reference bin.
struct PhysicsConfig {
  double time_step = 1.0 / 240;
  double max_settle_time = 6.0;   ///< simulated seconds before giving up on rest
  double rest_duration = 0.25;    ///< window over which a pile at rest moves less than:
  double rest_motion = 0.001;     ///< metres, for every body
  double rest_rotation = 0.02;    ///< radians, for every body
  double friction = 0.6;
  double restitution = 0.05;
  double density = 400;           ///< kg/m^3, to give every body a mass
  int batch = 4;                  ///< objects released together
  double batch_interval = 0.3;    ///< simulated seconds between releases
  int max_redrops = 3;            ///< times an object that left the bin is dropped again
};

/// \brief How a settle ended.
struct SettleReport {
  bool at_rest = false;
  double simulated_time = 0;
  int steps = 0;
};

/// \brief What carrying out a path did.
struct ExecutionReport {
  bool attached = false;                ///< the grasped body moved with the gripper
  std::optional<SceneObject> removed;   ///< the body taken out at the path's end, as it was there
  double simulated_time = 0;            ///< of the motion, the settling after it not included
  bool push_stopped = false;            ///< a sweep stopped short: the pile pushed back harder than the gripper's limit
  double peak_push_force = 0;           ///< the most the pile pushed back on a sweep, over 0.1 s (N)
  SettleReport settle;                  ///< the settling after the motion
};

/// \brief A pile drop's outcome.
struct DropReport {
  std::vector<SceneObject> objects;  ///< settled objects, all inside the bin
  SettleReport settle;
  int redropped = 0;                 ///< drops repeated because the object left the bin
  std::vector<std::string> lost;     ///< classes that left the bin every time
  double max_penetration = 0;        ///< deepest object-object overlap at the end (m)
};

/// \brief A Bullet world holding the static bin and the pile's bodies. Convex classes
/// collide as their convex hull (boxes and cylinders as exact primitives), concave ones
/// (bowl, mug, cup) as a compound of convex pieces, so a can can rest inside a bowl.
/// Deterministic: the same calls give the same poses.
class PileSimulator {
public:
  PileSimulator(const Bin& bin, const Catalog& catalog, const PhysicsConfig& config = {});
  ~PileSimulator();
  PileSimulator(const PileSimulator&) = delete;
  PileSimulator& operator=(const PileSimulator&) = delete;

  /// \brief Adds a dynamic body at the object's pose; returns its index.
  std::size_t add(const SceneObject& object);
  /// \brief Removes body `index` (a pick); later indices shift down by one.
  void remove(std::size_t index);
  /// \brief Steps until every body is at rest or the time cap is reached.
  SettleReport settle();
  /// \brief Steps a fixed simulated time.
  void step(double seconds);
  /// \brief Moves a kinematic paddle (a box of `size`: thickness along the motion, width
  /// across it, height) from `start` to `end` (world, the paddle's centre) at `speed`,
  /// then removes it and settles. A sweep of the pile.
  SettleReport sweep(const Eigen::Vector3d& start, const Eigen::Vector3d& end, const Eigen::Vector3d& size,
                     double speed = 0.15);

  /// \brief Carries out a planned path: the palm and the two fingers of `gripper`, kinematic
  /// boxes, follow the waypoints at their times (poses interpolated, the opening changing
  /// over each motion), pushing whatever they meet. At the first waypoint that is `holding`,
  /// body `grasped` is attached to the tool and moves with it, so what rests on it slides or
  /// falls as physics says; at the path's end (the drop-off, outside the bin) it is taken out
  /// of the world. `grasped` = -1 (a sweep, or a grasp that would not hold on the true shape)
  /// lifts nothing; on a grasp the jaws then stay as open as they came down. Then settles. Throws std::invalid_argument on a path of fewer than two
  /// waypoints or times that go back, std::out_of_range on a body that does not exist.
  ExecutionReport execute(const Path& path, const GripperModel& gripper, int grasped);

  /// \brief The bodies as scene objects with their current poses.
  std::vector<SceneObject> objects() const;
  std::size_t size() const;
  /// \brief Deepest penetration between two objects' collision shapes now (m, >= 0).
  double maxPenetration() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// \brief Drops objects of the given classes into the bin in batches, from random places
/// and orientations just above the pile; settles; and drops again (up to max_redrops)
/// any that left the bin. Objects `placed_first` (arrange()) stand in the bin before the
/// first batch falls; one that leaves the bin is dropped again like any other.
DropReport dropPile(const Bin& bin, const Catalog& catalog, const std::vector<std::string>& classes,
                    std::uint64_t seed, const PhysicsConfig& config = {},
                    const std::vector<SceneObject>& placed_first = {});

/// \brief `count` class names drawn uniformly from `pool` with the generator seeded by `seed`.
std::vector<std::string> drawClasses(const std::vector<std::string>& pool, int count, std::uint64_t seed);

}  // namespace pilepick
