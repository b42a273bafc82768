#pragma once
/// \file
/// \brief Seeded randomness that gives the same numbers on every machine and thread
/// count: splitmix64 hashing and a small generator built on it.
#include <cmath>
#include <cstdint>

#include <Eigen/Geometry>

namespace pilepick {

/// \brief splitmix64's finaliser: a strong 64-bit mix.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// \brief The seed of item `index` of a run seeded with `seed` (a scene of a dataset,
/// a pixel of a frame): independent of the order items are processed in.
inline std::uint64_t seedFor(std::uint64_t seed, std::uint64_t index) { return mix64(mix64(seed) ^ mix64(index + 0x632be59bd9b4e019ull)); }

/// \brief Uniform (0, 1) from a 64-bit hash.
inline double unitFromHash(std::uint64_t h) { return (static_cast<double>(h >> 11) + 0.5) / 9007199254740992.0; }

/// \brief A splitmix64 stream. Its distributions are written out here, not taken from
/// the standard library, whose algorithms differ between implementations.
class Rng {
public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() { return mix64(state_++); }
  /// \brief Uniform in (0, 1).
  double uniform() { return unitFromHash(next()); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// \brief Uniform integer in [0, n).
  std::uint64_t below(std::uint64_t n) { return static_cast<std::uint64_t>(uniform() * static_cast<double>(n)) % n; }
  /// \brief Standard normal (Box-Muller).
  double normal() { return std::sqrt(-2 * std::log(uniform())) * std::cos(2 * M_PI * uniform()); }
  /// \brief Uniformly distributed rotation (Shoemake, 1992).
  Eigen::Quaterniond rotation() {
    const double u1 = uniform(), u2 = 2 * M_PI * uniform(), u3 = 2 * M_PI * uniform();
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    return Eigen::Quaterniond(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3));
  }

private:
  std::uint64_t state_;
};

}  // namespace pilepick
