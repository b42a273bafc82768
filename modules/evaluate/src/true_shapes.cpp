#include "pilepick/evaluate/true_shapes.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pilepick {

std::vector<int> allBlockers(const std::vector<std::vector<int>>& direct, int target) {
  const int n = static_cast<int>(direct.size());
  if (target < 0 || target >= n) throw std::out_of_range("allBlockers: target " + std::to_string(target) + " out of range");
  std::vector<char> seen(n, 0);
  std::vector<int> stack{target}, out;
  seen[target] = 1;
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    for (int j : direct[k]) {
      if (j < 0 || j >= n) throw std::out_of_range("allBlockers: blocker " + std::to_string(j) + " out of range");
      if (seen[j]) continue;
      seen[j] = 1;
      out.push_back(j);
      stack.push_back(j);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::vector<int>> withoutInterlocks(const std::vector<std::vector<int>>& direct) {
  const int n = static_cast<int>(direct.size());
  std::vector<std::vector<int>> out(direct.size());
  for (int i = 0; i < n; ++i)
    for (int j : direct[i]) {
      if (j < 0 || j >= n) throw std::out_of_range("withoutInterlocks: blocker " + std::to_string(j) + " out of range");
      if (std::find(direct[j].begin(), direct[j].end(), i) == direct[j].end()) out[i].push_back(j);
    }
  return out;
}

bool liftable(int i, const std::vector<std::vector<int>>& direct, const std::vector<char>& removed) {
  if (i < 0 || i >= static_cast<int>(direct.size()))
    throw std::out_of_range("liftable: object " + std::to_string(i) + " out of range");
  return std::all_of(direct[i].begin(), direct[i].end(),
                     [&](int j) { return j >= 0 && j < static_cast<int>(removed.size()) && removed[j]; });
}

}  // namespace pilepick
