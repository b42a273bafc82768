#pragma once
/// \file
/// \brief The learned segmenter with one part of its output replaced by the frame's truth,
/// to tell what better masks or a better recall would be worth to the decisions:
///  - `net+true-masks`: each detection matched to an object (full masks, IoU >= 0.5) takes
///    that object's true full mask; class and score stay the net's;
///  - `net+missed`: every visible object no detection matched joins, with its true full
///    mask and class;
///  - `net+true-masks+missed`: both;
///  - `net+true-seen`: a matched detection's mask is right where its object is seen and the
///    net's where another object is seen (the hidden part stays the net's guess);
///  - `net+true-hidden`: the other way round: the net's mask where no other object is seen,
///    the truth where one is. The two split what true full masks are worth.
#include <optional>
#include <string>
#include <vector>

#include "pilepick/pipeline/perceive_job.h"

namespace pilepick {

struct TruthAblation {
  bool true_masks = false;
  bool add_missed = false;
  bool true_seen = false;    ///< only the part of the mask outside other objects' seen pixels
  bool true_hidden = false;  ///< only the part inside them
};

/// The ablation a segmenter name asks for; nullopt for any other name.
std::optional<TruthAblation> truthAblationOf(const std::string& segmenter);

/// The ablations' segmenter names, in the order above.
const std::vector<std::string>& truthAblationNames();

/// True for the net and its ablations: the segmenters that run the learned model.
inline bool runsTheNet(const std::string& segmenter) { return segmenter == "net" || truthAblationOf(segmenter); }

/// Applies `ablation` to the net's instances of `p` and records which object each instance
/// shows (`p.frame_object`). Throws InputError without a rendered frame.
void applyTruth(Perception& p, TruthAblation ablation);

}  // namespace pilepick
