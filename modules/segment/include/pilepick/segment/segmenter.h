#pragma once
/// \file
/// \brief Segmenters: an image (RGB and/or depth) in, object instances with full
/// (amodal) masks out. Backends: ground truth, the learned network, a predictions file.
#include <memory>
#include <string>

#include "pilepick/core/frame.h"
#include "pilepick/core/image.h"
#include "pilepick/core/instances.h"

namespace pilepick {

/// \brief What a segmenter looks at; either image may be empty if the backend does not
/// need it. `image_id` names the image for backends that look results up.
struct SegmentInput {
  const Image<std::uint8_t>* rgb = nullptr;
  const Image<float>* depth = nullptr;  ///< metres, NaN = no return
  long image_id = -1;
  /// A class the caller is looking for (0: none): a backend that scores its detections may
  /// keep this class's down to a lower score than the others (NetDecode::wanted_score).
  int wanted_class = 0;
};

/// \brief The interface every backend implements.
class Segmenter {
public:
  virtual ~Segmenter() = default;
  /// \brief The instances found in one image.
  virtual Instances segment(const SegmentInput& input) = 0;
  /// \brief The backend's name, for reports.
  virtual std::string name() const = 0;
};

/// \brief Ground truth of a rendered frame: every object with a visible pixel, its full
/// and visible mask, score 1. For testing what comes after segmentation.
Instances oracleInstances(const Frame& frame);

/// \brief `strongest_first` without the instances whose full mask overlaps an earlier
/// kept one's by an IoU above `max_iou`, whatever the classes: one object detected twice
/// would otherwise give fusion two surfaces fighting over one. Instances keep their order.
Instances withoutRepeats(Instances strongest_first, float max_iou);

/// \brief `strongest_first` reordered for a search of `wanted_class`: its instances go
/// before the other classes' that score below `below`, each group in its order, so that
/// withoutRepeats keeps the wanted one where the net is unsure what it sees.
Instances wantedFirst(Instances strongest_first, int wanted_class, float below);

/// \brief The detections of `fainter` that score below `below`, whose full mask lies at
/// least `min_inside` of it within `target`'s and overlaps none of `kept` by an IoU above
/// `max_iou`: what may stand in or lie on the target, too faint to keep anywhere else. A
/// pick that misses it meets it unseen: a cup left in the bowl the hand lifts.
Instances faintOnTarget(const Instances& kept, const Instance& target, Instances fainter, float below, float min_inside,
                        float max_iou);

}  // namespace pilepick
