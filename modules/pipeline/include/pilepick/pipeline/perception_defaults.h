#pragma once
/// \file
/// \brief How perception treats the learned segmenter's masks, shared by the jobs that
/// perceive and by those that score perception.

namespace pilepick {

/// \brief The model perception runs, relative to the data folder (dataFolder): `pick-seen-px.pt`
/// tuned on piles as people leave them, half of them through noisy depth.
constexpr const char* kPerceptionModel = "datasets/models/pick-arranged.pt";

/// \brief Pixels shaved off predicted full masks before the occlusion vote (see
/// OcclusionConfig::mask_margin_px); ground truth and clusters need none.
constexpr int kPredictedMaskMargin = 3;

/// \brief Where perception cuts the net's full-mask probabilities. Lower than the
/// segmenter's own 0.5: the hidden part under an occluder is the least certain, and the
/// blocking relation needs it (an occlusion edge is an overlap of full masks).
constexpr float kPerceptionMaskThreshold = 0.2f;

/// \brief The lowest detection score perception keeps. Lower than the segmenter's 0.3: a
/// faint blocker missed is a wrong pick, and the judge weighs a faint false one's pairs
/// (the choice on the tuning piles: docs/decision-maker-log.md).
constexpr float kPerceptionScoreThreshold = 0.2f;

/// \brief The second look for the target runs when no detection of its class scores this.
constexpr float kSecondLookBelow = 0.3f;

/// \brief Once the target is found, detections of any class lying on its full mask are kept
/// down to this score: what lies on the target is what a pick of it meets (at or above
/// kPerceptionScoreThreshold: no lower than elsewhere; the choice on the tuning piles:
/// docs/decision-maker-log.md).
constexpr float kOnTargetScore = 0.1f;
/// \brief How much of such a detection's full mask lies within the target's.
constexpr float kOnTargetInside = 0.8f;

}  // namespace pilepick
