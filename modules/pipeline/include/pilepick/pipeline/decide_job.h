#pragma once
/// \file
/// \brief `pilepick decide`: the decision-maker's next action and picking order for a target
/// class, on a scene (perceived first) or on a perception folder.
#include <map>
#include <optional>
#include <string>

#include "pilepick/core/action.h"
#include "pilepick/core/gripper.h"
#include "pilepick/decision/decision_maker.h"
#include "pilepick/decision/shape_fit.h"
#include "pilepick/pipeline/perceive_job.h"
#include "pilepick/scene/catalog.h"

namespace pilepick {

/// \brief What to decide on.
struct DecideJob {
  PerceiveJob perceive;    ///< the scene (or cloud) to perceive first, with its segmenter
  std::string perception;  ///< a folder perceive wrote; with a scene too, its camera must be the scene's
  std::string target;      ///< class name
  std::string gripper;     ///< gripper YAML
  /// \brief Learned blocking judges (train-blocking) by the segmenter that made the masks;
  /// a segmenter without one is judged by the thresholds.
  std::map<std::string, std::string> blocking_models;
  /// \brief A judge for whatever segmenter, in place of `blocking_models`; "none": the thresholds.
  std::string blocking_model;
  std::string out;
};

/// \brief The scene's bin as the decision-maker sees it (decision depends on core only).
BinGeometry binGeometry(const Bin& bin);

/// \brief The target of `class_name` as the decision-maker wants it: id and size from the
/// catalog. Throws InputError naming `--target` for an unknown class.
TargetSpec targetOf(const Catalog& catalog, const std::string& class_name);

/// \brief The decision-maker's defaults with `judge` (null: the thresholds) and the catalog's
/// class sizes, which a judge's pair features need: every caller with a judge starts here.
DecisionParams decisionParams(const Catalog& catalog, const BlockingModel* judge);

/// \brief A fitter of the catalog's class meshes to segments, for the learned judge.
ShapeFitter shapeFitterOf(const Catalog& catalog);

/// \brief decision.json: target, next action (grasp with its candidates and rejections, or
/// sweep), picking order, blocking edges, hiding places and the reasoning.
std::string encodeDecisionJson(const Decision& decision, const Segments& segments);

/// \brief One line saying what the robot does next, for people.
std::string headline(const Decision& decision, const Segments& segments);

/// \brief A decision with the view it was made on: what planning and the pictures need.
struct DecidedView {
  std::string segmenter;                  ///< what made the masks: it picks the blocking judge
  CameraModel camera;
  std::optional<Bin> bin;                 ///< known for scenes and for perceptions of scenes
  Segments segments;
  OcclusionGraph graph;
  Image<std::uint8_t> rgb;                ///< the camera image, or grey when there is none
  Image<float> depth;                     ///< Z-depth of the view; empty when a folder has no cloud
  std::string second_look;                ///< what looking again for the target found (net); empty when it did not look
  std::optional<OccupancyMap> occupancy;
  GripperModel gripper;
  ShapeFits fits;                         ///< the class shapes fitted to the segments (with a learned judge)
  Decision decision;
};

/// \brief Perceives the scene (or reads the perception folder) and fits the class shapes,
/// without deciding: one view can then be decided on for several targets. (The net's second
/// look is for `job.target`.) `catalog` is job.perceive.catalog loaded. Writes nothing.
DecidedView perceiveView(const DecideJob& job, const Catalog& catalog);

/// \brief Decides on a perceived view for `job.target`, with `job`'s judges; `catalog` is
/// job.perceive.catalog loaded (once, by the caller: a view may be decided on many times).
void decideIn(DecidedView& view, const DecideJob& job, const Catalog& catalog);

/// \brief perceiveView + decideIn with job.perceive.catalog; writes nothing.
DecidedView decideView(const DecideJob& job);

/// \brief Writes decision.json and decision.png of `view` into `out`.
void writeDecision(const DecidedView& view, const std::string& out);

/// \brief decision.png's picture: the segments over the camera image, the decided action
/// drawn and its headline.
Image<std::uint8_t> decisionPicture(const DecidedView& view);

/// \brief decideView + writeDecision into `job.out`.
Decision runDecideJob(const DecideJob& job);

}  // namespace pilepick
