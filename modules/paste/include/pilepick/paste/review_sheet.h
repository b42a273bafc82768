#pragma once
/// \file
/// \brief The contact sheet a person reviews extracted masks on: per photo, the photo, its
/// mask and the cut-out, and why it looks doubtful (a red bar marks those).
#include <cstdint>
#include <string>
#include <vector>

#include "pilepick/core/image.h"
#include "pilepick/core/mask.h"

namespace pilepick {

/// \brief One photo's row, its pictures already small.
struct ReviewRow {
  std::string label;             ///< CLASS/NAME
  std::string doubt;             ///< empty: nothing doubtful
  Image<std::uint8_t> photo;     ///< RGB, kReviewHeight high
  Mask mask;                     ///< the same size
};

constexpr int kReviewHeight = 96;

/// \brief A row for `photo` and its `mask` (the photo's size), shrunk to kReviewHeight.
ReviewRow reviewRow(const std::string& label, const std::string& doubt, const Image<std::uint8_t>& photo, const Mask& mask);

/// \brief The rows one under the other: photo, mask (white), cut-out on grey, label.
Image<std::uint8_t> reviewSheet(const std::vector<ReviewRow>& rows);

}  // namespace pilepick
