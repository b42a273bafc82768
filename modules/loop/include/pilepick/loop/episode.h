#pragma once
/// \file
/// \brief The closed loop in simulation: Bullet holds the true pile; each step renders a
/// frame of it, segments, perceives, decides, plans and carries the path out in the
/// simulator, then looks again, until the target is out of the bin.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pilepick/core/image.h"
#include "pilepick/core/path.h"
#include "pilepick/core/planner_settings.h"
#include "pilepick/scene/scene.h"

namespace pilepick {

struct DecidedView;

/// \brief The policies an episode can run: the decision-maker with its learned judges,
/// the decision-maker with thresholds only, and three baselines from the literature that
/// grasp the target when it is seen and otherwise a visible object chosen at random, the
/// largest first (Mechanical Search's heuristic baseline) or the highest first.
const std::vector<std::string>& policyNames();

/// \brief How episodes run: the files they use and their limits.
struct EpisodeSettings {
  std::string policy = "pilepick";  ///< one of policyNames()
  std::string segmenter = "oracle"; ///< oracle | net
  int step_limit = 10;              ///< actions at most
  std::string catalog;              ///< object catalog YAML
  std::string model;                ///< the net's model file(s), comma-separated
  std::string gripper;              ///< gripper YAML
  std::string planner;              ///< planner YAML
  std::map<std::string, std::string> blocking_models;  ///< judge file per segmenter (pilepick policy)
  double resolution = 0.005;        ///< occupancy voxel edge (m)
  /// \brief Decisions taken again in one step when the planner finds no path for a grasp:
  /// the segment it failed on is left out and the decision goes down its ranking.
  int replans = 3;
  /// \brief Threads of one step's shape fits and grasp estimates (0: one per core); the
  /// episode does not depend on them.
  int threads = 0;
};

/// \brief Seconds each stage of one step took (not part of an episode's bytes).
struct StageTimes {
  double render = 0, segment = 0, perceive = 0, decide = 0, plan = 0, execute = 0;
};

/// \brief What one object did during a step.
struct ObjectMotion {
  int object = -1;        ///< index in the pile at the step's start
  std::string class_name;
  double moved = 0;       ///< distance its centre moved (m)
};

/// \brief One look-decide-plan-move cycle.
struct EpisodeStep {
  int index = 0;
  int objects = 0;                   ///< in the pile at the start of the step
  int segments = 0;                  ///< what perception found
  std::vector<std::string> seen;     ///< classes of the segments
  bool target_seen = false;          ///< a segment of the target class has visible points
  std::string action = "none";       ///< grasp | sweep | push (a sweep through a seen object that cannot be grasped) | none
  int segment = -1;                  ///< grasped segment, or -1
  std::string segment_class;
  std::string decision;              ///< the decision's headline
  bool planned = false;              ///< a path was found
  std::string plan_reason;           ///< why not, when not
  std::vector<std::string> unplanned;  ///< actions decided first in this step that had no path (stepSummary)
  int waypoints = 0;
  int grasped_object = -1;           ///< the true object the grasped segment shows, or -1
  bool holds_on_true_shape = false;  ///< the grasp holds on the true meshes (grasps only)
  std::string removed;               ///< class of the object taken out; empty when none
  bool wrong_pick = false;           ///< taken out, neither the target nor blocking it
  std::vector<ObjectMotion> disturbed;  ///< moved > 1 cm without being taken
  std::vector<ObjectMotion> fell_out;   ///< left the bin without being taken
  bool push_stopped = false;         ///< a sweep stopped where the pile pushed back too hard
  double peak_push_force = 0;        ///< the most the pile pushed back on a sweep (N)
  double simulated_seconds = 0;      ///< of the motion
  StageTimes times;
};

/// \brief One line on a step: the action decided and what became of it ("no plan: why",
/// "slipped on the true shape", "took CLASS", "moved nothing").
std::string stepSummary(const EpisodeStep& step);

/// \brief A whole episode.
struct EpisodeRecord {
  std::string target;
  std::string policy, segmenter;
  bool success = false;      ///< the target is out of the bin
  std::string end;           ///< "target out", "step limit", "no plan twice", "nothing to do twice"
  int actions = 0;           ///< steps whose path was carried out
  int sweeps = 0;            ///< sweeps, pushes and drags
  int wrong_picks = 0;
  int disturbed = 0;         ///< objects moved > 1 cm without being picked, summed over steps
  int fell_out = 0;          ///< objects that left the bin without being picked
  int planning_failures = 0;
  int grasps_failed_on_true_shape = 0;
  std::vector<EpisodeStep> steps;
};

/// \brief What a step leaves for pictures: the view decided on and the path.
struct StepPictures {
  const DecidedView& view;
  const Path& path;
  const PlannerSettings& planner;
};

/// \brief Runs episodes with settings loaded once (catalog, model, judges, gripper, planner).
class EpisodeRunner {
public:
  /// \brief Throws InputError for an unknown policy or segmenter, a step limit below 1, or a
  /// file that cannot be read.
  explicit EpisodeRunner(const EpisodeSettings& settings);
  ~EpisodeRunner();
  EpisodeRunner(const EpisodeRunner&) = delete;
  EpisodeRunner& operator=(const EpisodeRunner&) = delete;

  /// \brief One episode from the settled pile `start` for `target` (a catalog class).
  /// `seed` drives the random policy and the camera's noise. `each_step`, when given, sees
  /// every step's view and path before the pile moves. Deterministic: the same pile, target
  /// and seed give the same record (times aside), whatever the threads.
  EpisodeRecord run(const Scene& start, const std::string& target, std::uint64_t seed,
                    const std::function<void(const EpisodeStep&, const StepPictures&)>& each_step = {}) const;

  const EpisodeSettings& settings() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// \brief episode.json: the record without its times, indented, keys in a fixed order.
std::string encodeEpisodeJson(const EpisodeRecord& record);

/// \brief The stage times of every step, as JSON (apart, so that episode.json replays byte
/// for byte).
std::string encodeEpisodeTimes(const EpisodeRecord& record);

}  // namespace pilepick
