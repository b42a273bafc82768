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

bool rightPick(int g, const std::vector<std::string>& classes, const std::string& target,
               const std::vector<std::vector<int>>& direct, const std::vector<std::vector<int>>& lift) {
  if (g < 0) return false;
  if (g >= static_cast<int>(classes.size())) throw std::out_of_range("rightPick: object " + std::to_string(g) + " out of range");
  if (!liftable(g, lift, {})) return false;
  if (classes[g] == target) return true;
  for (std::size_t i = 0; i < classes.size(); ++i)
    if (classes[i] == target) {
      const std::vector<int> all = allBlockers(direct, static_cast<int>(i));
      if (std::find(all.begin(), all.end(), g) != all.end()) return true;
    }
  return false;
}

}  // namespace pilepick
