#pragma once
/// \file
/// \brief How a pile's objects are left: the shares placed each way rather than dropped
/// (the physics module places them, configs name them).

namespace pilepick {

/// \brief Shares of a pile's objects placed each way (each 0..1, summing to at most 1); the
/// rest are dropped. Nested and stacked shares count both objects of a pair.
struct Arrangements {
  double upright = 0;  ///< standing on the floor, their axis up
  double nested = 0;   ///< an object standing in a bowl, mug or cup wide enough for it
  double stacked = 0;  ///< an object lying flat on a flat box
  double leaning = 0;  ///< a tall object tilted against a wall

  bool any() const { return upright + nested + stacked + leaning > 0; }
};

}  // namespace pilepick
