#include "pilepick/fusion/surface_ownership.h"

#include <cmath>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace pilepick {
namespace {

/// Candidate sets per pixel as bit words, so any number of instances fits.
class CandidateSets {
public:
  /// Reuses `bits` as storage: the buffers of one frame serve the next.
  CandidateSets(std::size_t pixels, std::size_t instances, std::vector<std::uint64_t>& bits)
      : words_((instances + 63) / 64), bits_(bits) {
    bits_.assign(pixels * words_, 0);
  }
  void add(std::size_t p, std::size_t i) { bits_[p * words_ + i / 64] |= std::uint64_t{1} << (i % 64); }
  bool has(std::size_t p, std::size_t i) const { return (bits_[p * words_ + i / 64] >> (i % 64)) & 1u; }
  template <typename F>
  void forEach(std::size_t p, F&& f) const {
    for (std::size_t w = 0; w < words_; ++w)
      for (std::uint64_t b = bits_[p * words_ + w]; b; b &= b - 1) f(w * 64 + static_cast<std::size_t>(__builtin_ctzll(b)));
  }
  std::size_t words() const { return words_; }

private:
  std::size_t words_;
  std::vector<std::uint64_t>& bits_;
};

/// Per-thread buffers the size of the image. Fresh pages cost a fault each, which on this
/// kind of machine costs more than the whole flood; an online loop fuses frame after frame.
struct Scratch {
  std::vector<std::uint64_t> candidates;
  std::vector<std::uint8_t> count, visible_count, sure_count, seen;
  std::vector<std::uint16_t> visible_owner;
  std::vector<float> worst, sum;
};

void checkSize(const Mask& m, const Image<float>& depth, std::size_t i, const char* what) {
  if (m.width != depth.width || m.height != depth.height)
    throw std::invalid_argument("instance " + std::to_string(i) + ": " + what + " mask is " + std::to_string(m.width) + "x" +
                                std::to_string(m.height) + ", the depth image " + std::to_string(depth.width) + "x" +
                                std::to_string(depth.height));
}

}  // namespace

Image<std::uint16_t> assignSurfaces(const Image<float>& depth, const Instances& instances, const OwnershipConfig& config) {
  const int W = depth.width, H = depth.height;
  const std::size_t N = static_cast<std::size_t>(W) * H;
  if (instances.size() >= 65535) throw std::invalid_argument("assignSurfaces: more than 65534 instances");
  Image<std::uint16_t> owner(W, H, 1, 0);
  thread_local Scratch scratch;
  CandidateSets cand(N, instances.size(), scratch.candidates);
  std::vector<std::uint8_t>&count = scratch.count, &visible_count = scratch.visible_count;
  std::vector<std::uint16_t>& visible_owner = scratch.visible_owner;
  std::vector<std::uint8_t>& sure_count = scratch.sure_count;
  sure_count.assign(N, 0);
  count.assign(N, 0);
  visible_count.assign(N, 0);
  visible_owner.assign(N, 0);
  for (std::size_t i = 0; i < instances.size(); ++i) {
    checkSize(instances[i].full, depth, i, "full");
    const bool has_visible = !instances[i].visible.empty();
    if (has_visible) checkSize(instances[i].visible, depth, i, "visible");
    const bool has_sure = !instances[i].sure.empty();
    if (has_sure) checkSize(instances[i].sure, depth, i, "sure");
    // Only the mask's box: the masks are image-sized, the objects small.
    const PixelBox box = boundingBox(instances[i].full);
    for (int v = box.y; v < box.y + box.height; ++v)
      for (std::size_t p = static_cast<std::size_t>(v) * W + box.x, end = p + box.width; p < end; ++p)
        if (instances[i].full.data[p]) {
          cand.add(p, i);
          if (count[p] < 255) ++count[p];
          if ((!has_sure || instances[i].sure.data[p]) && sure_count[p] < 255) ++sure_count[p];
        }
    if (has_visible)
      for (std::size_t p = 0; p < N; ++p)
        if (instances[i].visible.data[p]) {
          visible_owner[p] = static_cast<std::uint16_t>(i + 1);
          if (visible_count[p] < 255) ++visible_count[p];
        }
  }
  auto valid = [&](std::size_t p) { return std::isfinite(depth.data[p]); };
  // A pixel only the unsure edge of one full mask covers: its surface is that object's only
  // where it continues the object's surface smoothly, not across a crease onto a neighbour.
  auto fringe = [&](std::size_t p) { return count[p] == 1 && sure_count[p] == 0 && visible_count[p] == 0; };

  // Seeds: a visible mask claiming the pixel alone, else a full mask covering it alone and
  // sure of it.
  // The flood is a bottleneck (minimax) Dijkstra: a pixel goes to the label whose path has
  // the smallest worst step, the sum breaking ties. A step costs how far the depth departs
  // from the surface extrapolated from the two pixels behind it, so a flood runs freely
  // along smooth and curved surfaces but pays at a crease, where one object meets another.
  struct Item {
    float worst, sum;
    std::uint32_t pixel;
    std::uint16_t label;
    bool operator>(const Item& o) const {
      return std::tie(worst, sum, pixel, label) > std::tie(o.worst, o.sum, o.pixel, o.label);
    }
  };
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::vector<float>&worst = scratch.worst, &sum = scratch.sum;
  worst.assign(N, INFINITY);
  sum.assign(N, INFINITY);
  for (std::size_t p = 0; p < N; ++p) {
    if (!valid(p) || count[p] == 0) continue;
    std::uint16_t label = 0;
    if (visible_count[p] == 1) label = visible_owner[p];
    else if (count[p] == 1 && sure_count[p] == 1) cand.forEach(p, [&](std::size_t i) { label = static_cast<std::uint16_t>(i + 1); });
    if (label) {
      owner.data[p] = label;
      worst[p] = sum[p] = 0;
    }
  }
  const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
  // Occluding contours seed too: a contested pixel on the edge of i's full mask whose
  // neighbour outside the mask lies a step farther shows i's surface in front of what is
  // seen beyond its edge, when every other candidate there also covers that neighbour (so
  // the step cannot be their contour). An object lying wholly inside others' silhouettes,
  // a can across a bowl, has no pixel of its own and would otherwise be seen by nobody.
  std::vector<std::pair<std::size_t, std::uint16_t>> contour_seeds;
  for (std::size_t p = 0; p < N; ++p) {
    if (owner.data[p] || !valid(p) || count[p] < 2 || visible_count[p]) continue;
    const int u = static_cast<int>(p % W), v = static_cast<int>(p / W);
    std::uint16_t label = 0;
    bool clash = false;
    cand.forEach(p, [&](std::size_t i) {
      for (int k = 0; k < 4; ++k) {
        const int nu = u + du[k], nv = v + dv[k];
        if (nu < 0 || nv < 0 || nu >= W || nv >= H) continue;
        const std::size_t q = static_cast<std::size_t>(nv) * W + nu;
        if (cand.has(q, i) || !valid(q) || depth.data[q] - depth.data[p] <= config.max_step) continue;
        bool others_cover = true;
        cand.forEach(p, [&](std::size_t j) { others_cover = others_cover && (j == i || cand.has(q, j)); });
        if (!others_cover) continue;
        if (label && label != i + 1) clash = true;
        label = static_cast<std::uint16_t>(i + 1);
      }
    });
    if (label && !clash) contour_seeds.push_back({p, label});
  }
  for (const auto& [p, label] : contour_seeds) {
    owner.data[p] = label;
    worst[p] = sum[p] = 0;
  }

  // Only seeds on the border of contested pixels start floods: the rest is settled.
  for (std::size_t p = 0; p < N; ++p) {
    if (!owner.data[p]) continue;
    const int u = static_cast<int>(p % W), v = static_cast<int>(p / W);
    for (int k = 0; k < 4; ++k) {
      const int nu = u + du[k], nv = v + dv[k];
      if (nu < 0 || nv < 0 || nu >= W || nv >= H) continue;
      const std::size_t q = static_cast<std::size_t>(nv) * W + nu;
      if (!owner.data[q] && (count[q] > 1 || fringe(q))) {
        queue.push({0.f, 0.f, static_cast<std::uint32_t>(p), owner.data[p]});
        break;
      }
    }
  }

  // behind[p] holds i when the flood of i met a step towards the camera at p: i is hidden
  // there. Such steps are rare, so the sets are kept sparse.
  std::unordered_map<std::size_t, std::vector<std::uint16_t>> behind;
  auto flood = [&]() {
    while (!queue.empty()) {
      const Item item = queue.top();
      queue.pop();
      const std::size_t p = item.pixel;
      const std::uint16_t label = item.label;
      if (owner.data[p] != label || item.worst > worst[p] || (item.worst == worst[p] && item.sum > sum[p])) continue;
      const int u = static_cast<int>(p % W), v = static_cast<int>(p / W);
      for (int k = 0; k < 4; ++k) {
        const int nu = u + du[k], nv = v + dv[k];
        if (nu < 0 || nv < 0 || nu >= W || nv >= H) continue;
        const std::size_t q = static_cast<std::size_t>(nv) * W + nu;
        if (!valid(q) || !cand.has(q, label - 1u)) continue;
        if (visible_count[q] == 1 && visible_owner[q] != label) continue;
        const double step = depth.data[q] - depth.data[p];
        if (std::abs(step) > config.max_step) {
          if (step < 0) behind[q].push_back(static_cast<std::uint16_t>(label - 1u));
          continue;
        }
        double bend = std::abs(step);
        const int bu = u - du[k], bv = v - dv[k];
        if (bu >= 0 && bv >= 0 && bu < W && bv < H) {
          const std::size_t b = static_cast<std::size_t>(bv) * W + bu;
          if (owner.data[b] == label && valid(b)) bend = std::abs(step - (depth.data[p] - depth.data[b]));
        }
        if (fringe(q) && bend > config.fringe_bend) continue;
        const float nw = std::max(item.worst, static_cast<float>(bend)), ns = item.sum + static_cast<float>(bend);
        if (nw < worst[q] || (nw == worst[q] && ns < sum[q])) {
          worst[q] = nw;
          sum[q] = ns;
          owner.data[q] = label;
          queue.push({nw, ns, static_cast<std::uint32_t>(q), label});
        }
      }
    }
  };
  flood();

  // Overlap regions no flood reached: the one candidate not known to lie behind them owns
  // them; its new seeds flood on. Repeat until nothing changes.
  std::vector<std::uint8_t>& seen = scratch.seen;
  seen.assign(N, 0);
  std::vector<std::size_t> touched;
  for (bool changed = true; changed;) {
    changed = false;
    for (const std::size_t p : touched) seen[p] = 0;
    touched.clear();
    for (std::size_t start = 0; start < N; ++start) {
      if (seen[start] || owner.data[start] || !valid(start) || count[start] < 2) continue;
      std::vector<std::size_t> region{start};
      seen[start] = 1;
      touched.push_back(start);
      std::vector<std::uint8_t> excluded(instances.size(), 0), present(instances.size(), 0);
      for (std::size_t r = 0; r < region.size(); ++r) {
        const std::size_t p = region[r];
        cand.forEach(p, [&](std::size_t i) { present[i] = 1; });
        if (const auto it = behind.find(p); it != behind.end())
          for (const std::uint16_t i : it->second) excluded[i] = 1;
        const int u = static_cast<int>(p % W), v = static_cast<int>(p / W);
        for (int k = 0; k < 4; ++k) {
          const int nu = u + du[k], nv = v + dv[k];
          if (nu < 0 || nv < 0 || nu >= W || nv >= H) continue;
          const std::size_t q = static_cast<std::size_t>(nv) * W + nu;
          if (seen[q] || owner.data[q] || !valid(q) || count[q] < 2) continue;
          if (std::abs(depth.data[q] - depth.data[p]) > config.max_step) continue;
          seen[q] = 1;
          touched.push_back(q);
          region.push_back(q);
        }
      }
      int remaining = -1, n_remaining = 0;
      for (std::size_t i = 0; i < instances.size(); ++i)
        if (present[i] && !excluded[i]) {
          remaining = static_cast<int>(i);
          ++n_remaining;
        }
      if (n_remaining != 1) continue;
      const auto label = static_cast<std::uint16_t>(remaining + 1);
      for (const std::size_t p : region)
        if (cand.has(p, static_cast<std::size_t>(remaining))) {
          owner.data[p] = label;
          worst[p] = sum[p] = 0.f;
          queue.push({0.f, 0.f, static_cast<std::uint32_t>(p), label});
          changed = true;
        }
    }
    if (changed) flood();
  }
  return owner;
}

}  // namespace pilepick
