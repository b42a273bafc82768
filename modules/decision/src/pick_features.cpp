#include "pick_features.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "measurements.h"
#include "pilepick/core/mask.h"

namespace pilepick {
namespace pick_features {
namespace {

double safeLog(double v) { return std::log(std::max(v, 1e-6)); }

bool fitted(const PickView& v) { return v.fit && v.fit->fitted; }

using View = const PickView&;

// The ranker's measurements, in the order of its inputs. A new one goes at the end; one whose
// meaning changes under its name needs kPickFeatureSchema raised, so that rankers trained on
// the old meaning are refused instead of misread.
const measurements::Measurement<PickView> kMeasurements[] = {
    {"log_free", [](View v) { return safeLog(v.pick.free); }},
    {"log_useful", [](View v) { return safeLog(v.pick.useful); }},
    {"is_target", [](View v) { return v.is_target ? 1.0 : 0.0; }},
    {"score", [](View v) { return double(v.segment.score); }},
    {"toward_score", [](View v) { return double(v.toward.score); }},
    {"hidden_fraction", [](View v) { return v.segment.hidden_fraction; }},
    {"toward_hidden", [](View v) { return v.toward.hidden_fraction; }},
    {"max_p_into", [](View v) { return v.max_p_into; }},
    {"pairs_into", [](View v) { return double(v.pairs_into); }},
    {"chain_steps", [](View v) { return double(v.chain_steps); }},
    {"toward_log_free", [](View v) { return safeLog(v.toward_free); }},
    {"log_rank_share", [](View v) { return safeLog(v.pick.rank / std::max(v.top_rank, 1e-12)); }},
    {"targets", [](View v) { return double(v.targets); }},
    {"top_below_highest", [](View v) { return v.highest_top - v.segment.top.z(); }},
    {"log_full_px", [](View v) { return std::log1p(static_cast<double>(countPixels(v.segment.full))); }},
    {"log_visible_px", [](View v) { return std::log1p(static_cast<double>(countPixels(v.segment.visible))); }},
    {"shape_fitted", [](View v) { return fitted(v) ? 1.0 : 0.0; }},
    {"fit_residual_mm", [](View v) { return fitted(v) ? 1000 * v.fit->residual : 0.0; }},
    {"fit_outside_mask", [](View v) { return fitted(v) ? v.fit->outside_mask : 0.0; }},
    {"max_p_out", [](View v) { return v.max_p_out; }},
    {"p_from_toward", [](View v) { return v.p_from_toward; }},
    {"candidates", [](View v) { return double(v.candidates); }},
    {"top_height", [](View v) { return v.segment.top.z(); }},
    {"log_free_weighted", [](View v) { return v.log_free_weighted; }},
};

}  // namespace

std::vector<double> featuresOf(const PickView& v) { return measurements::valuesOf(kMeasurements, v); }

}  // namespace pick_features

const std::vector<std::string>& pickFeatureNames() {
  static const std::vector<std::string> names = measurements::namesOf(pick_features::kMeasurements);
  return names;
}

}  // namespace pilepick
