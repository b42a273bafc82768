#pragma once
/// \file
/// \brief How perception treats the learned segmenter's masks, shared by the jobs that
/// perceive and by those that score perception.

namespace pilepick {

/// \brief Pixels shaved off predicted full masks before the occlusion vote (see
/// OcclusionConfig::mask_margin_px); ground truth and clusters need none.
constexpr int kPredictedMaskMargin = 3;

/// \brief Where perception cuts the net's full-mask probabilities. Lower than the
/// segmenter's own 0.5: the hidden part under an occluder is the least certain, and the
/// blocking relation needs it (an occlusion edge is an overlap of full masks).
constexpr float kPerceptionMaskThreshold = 0.2f;

}  // namespace pilepick
