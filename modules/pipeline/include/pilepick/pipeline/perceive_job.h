#pragma once
/// \file
/// \brief `pilepick perceive`: a scene, or a recorded cloud with masks, to 3D segments, the
/// occlusion graph and the occupancy of the pile.
#include <memory>
#include <optional>
#include <string>

#include "pilepick/core/frame.h"
#include "pilepick/fusion/fusion.h"
#include "pilepick/fusion/support_plane.h"
#include "pilepick/occupancy/occupancy_map.h"
#include "pilepick/pipeline/perception_defaults.h"
#include "pilepick/pipeline/recorded_frame.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/segment/net_segmenter.h"

namespace pilepick {

/// \brief What to perceive and how. Either `scene`, or `cloud` (+ `camera`, + `masks`
/// unless the segmenter is `cluster`).
struct PerceiveJob {
  std::string scene;      ///< scene YAML: rendered by the synthetic camera
  RecordedInput recorded; ///< or a recorded frame: a cloud, a depth image, a BOP image (and its camera file)
  std::string masks;      ///< COCO results JSON or a folder of mask PNGs (one instance each)
  std::string segmenter;  ///< oracle | net | file | cluster; empty: oracle for scenes, file with masks, else cluster
  std::string model;      ///< net backend's model file
  std::string catalog;
  std::string out;
  float score_threshold = kPerceptionScoreThreshold;
  float mask_threshold = kPerceptionMaskThreshold;  ///< net only: full-mask probability cut
  float seen_threshold = NetDecode{}.seen_threshold;  ///< net only: seen-mask probability cut (NetDecode::seen_threshold)
  /// Net only: pixels beyond its full mask a mask may still own seen surface, off the floor
  /// and the walls (FusionConfig::mask_reach_px); 0: none.
  int mask_reach = 0;
  double resolution = 0.005;  ///< occupancy voxel edge, metres
  int mask_margin = -1;       ///< OcclusionConfig::mask_margin_px; -1: kPredictedMaskMargin for net, else 0
  /// The class the robot came for (0: none). When the net finds none of it, it looks once
  /// more for that class alone, down to `wanted_score`.
  int wanted_class = 0;
  float wanted_score = NetDecode{}.wanted_score;
  /// The second look runs when no detection of the wanted class scores at least this (at
  /// or below score_threshold: no other effect); its wanted-class detections then go before
  /// the other classes' below it (NetDecode::wanted_first_below).
  float second_look_below = kSecondLookBelow;
  /// Net only, with a wanted class found: detections of any class whose full mask lies on
  /// the target's are kept down to this score (faintOnTarget); at or above score_threshold,
  /// none are.
  float on_target_score = kOnTargetScore;
};

/// \brief One perceived view: the inputs as used and all that fusion made of them.
struct Perception {
  std::string source;      ///< the scene or cloud file
  std::string segmenter;
  CameraModel camera;
  Image<float> cloud;      ///< organized, camera frame
  Image<std::uint8_t> rgb; ///< may be empty
  std::optional<Bin> bin;  ///< known for scenes
  std::optional<Frame> frame;  ///< the rendered frame, for scenes: ground truth for scoring
  Instances instances;
  std::vector<int> frame_object;  ///< oracle only: the frame object each instance shows
  std::string wanted;             ///< net only: the wanted class's name (PerceiveJob::wanted_class); empty: none
  std::string second_look;        ///< what looking again for the wanted class, or on it, found; empty when it did not look
  std::optional<SupportPlane> support;  ///< recorded frames without a pose: the plane "up" was estimated from
  std::string input_note;         ///< recorded frames: how the organized frame was made
  Fusion fusion;
  Bounds3 bounds;          ///< the occupancy's region
};

/// \brief Loads, segments and fuses (no files written). Throws InputError on bad input.
Perception perceive(const PerceiveJob& job, const Catalog& catalog);

/// \brief The second half of perceive: segments `p.cloud` (and `p.rgb`, `p.frame`) with
/// `p.segmenter`, fuses, and sets the bounds. `net` may hold a loaded model to reuse.
void segmentAndFuse(Perception& p, const PerceiveJob& job, const Catalog& catalog, NetSegmenter* net = nullptr);

/// \brief The net segmenter of `job.model` as perception runs it: `job`'s score and mask
/// thresholds.
std::unique_ptr<NetSegmenter> perceptionNet(const PerceiveJob& job);

/// \brief For each segment of a perceived scene, the frame object it shows: the oracle
/// knows; for other segmenters the full masks are matched (IoU >= 0.5, one to one, best
/// score first); -1 for none. Empty for a view without a frame (a recorded cloud).
std::vector<int> frameObjectsOf(const Perception& perception);

/// \brief The occupancy of a perceived view over its bounds, its voxels labelled by the
/// segments' visible masks.
OccupancyMap occupancyOf(const Perception& perception, double resolution);

/// \brief Per pixel, segment index + 1 of the visible mask holding it (0: none): the labels
/// of an occupancy, the same whether the segments were just fused or read back from a folder.
Image<std::uint16_t> visibleOwners(const Segments& segments, const CameraModel& camera);

/// \brief Writes segments.json, occlusion.json, occlusion.dot, segments.pcd,
/// occupancy.bt, occupancy.ot and overlay.png into `out`, and the inputs as fused:
/// cloud.pcd, camera.yaml and instances.json (COCO results), from which `perceive --cloud
/// --camera --masks` repeats the run.
void writePerception(const Perception& perception, const OccupancyMap& occupancy, const std::string& out);

/// \brief perceive + occupancyOf + writePerception; returns the number of segments.
int runPerceiveJob(const PerceiveJob& job, const Catalog& catalog);
/// \brief The same with the catalog of `job.catalog`.
int runPerceiveJob(const PerceiveJob& job);

}  // namespace pilepick
