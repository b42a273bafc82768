#pragma once
/// \file
/// \brief How perception treats the learned segmenter's masks, shared by the jobs that
/// perceive and by those that score perception.

namespace pilepick {

/// \brief The model perception runs, relative to the data folder (dataFolder): `pick.pt` with a seen head
/// that also looks at the pixels.
constexpr const char* kPerceptionModel = "datasets/models/pick-seen-px.pt";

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

}  // namespace pilepick
