#pragma once
// A table of measurements, each a name and the function that computes it from a view of one
// thing measured: the names a learned model is trained and read by and the values it is fed
// come from the same row, so they cannot drift apart.
#include <cstddef>
#include <string>
#include <vector>

namespace pilepick::measurements {

template <typename View>
struct Measurement {
  const char* name;
  double (*of)(const View&);
};

// Every measurement of `table` on `view`, in the table's order.
template <typename View, std::size_t N>
std::vector<double> valuesOf(const Measurement<View> (&table)[N], const View& view) {
  std::vector<double> out;
  out.reserve(N);
  for (const Measurement<View>& m : table) out.push_back(m.of(view));
  return out;
}

// The names of `table`, in its order.
template <typename View, std::size_t N>
std::vector<std::string> namesOf(const Measurement<View> (&table)[N]) {
  std::vector<std::string> out;
  out.reserve(N);
  for (const Measurement<View>& m : table) out.emplace_back(m.name);
  return out;
}

}  // namespace pilepick::measurements
