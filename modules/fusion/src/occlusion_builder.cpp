#include "pilepick/fusion/occlusion_builder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace pilepick {
namespace {

struct PairVotes {
  int overlap = 0;
  std::vector<float> front_depth[2];  ///< depths of the overlap pixels each one owns
  int u0 = 1 << 30, v0 = 1 << 30, u1 = -1, v1 = -1;  ///< box of the overlap
};

double median(std::vector<float> v) {
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

/// Median depth of `label`'s owned pixels just around (and outside) the overlap box.
double surfaceNear(const Image<float>& depth, const Image<std::uint16_t>& owners, const Mask& other_full,
                   std::uint16_t label, const PairVotes& votes, int margin) {
  std::vector<float> d;
  const int u0 = std::max(0, votes.u0 - margin), v0 = std::max(0, votes.v0 - margin);
  const int u1 = std::min(depth.width - 1, votes.u1 + margin), v1 = std::min(depth.height - 1, votes.v1 + margin);
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) {
      const std::size_t p = static_cast<std::size_t>(v) * depth.width + u;
      if (owners.data[p] == label && !other_full.data[p] && std::isfinite(depth.data[p])) d.push_back(depth.data[p]);
    }
  return median(std::move(d));
}

/// `m` shaved by `r` pixels: a pixel stays when its (2r+1)^2 neighbourhood lies inside
/// (outside the image counts as outside). Separable: along rows, then along columns, each
/// with a running count of set pixels in the window.
Mask eroded(const Mask& m, int r) {
  const int W = m.width, H = m.height, span = 2 * r + 1;
  Mask rows(W, H, 1, 0), out(W, H, 1, 0);
  auto pass = [&](const Mask& in, Mask& res, int lines, int length, auto index) {
    for (int l = 0; l < lines; ++l) {
      int inside = 0;
      for (int k = 0; k < length; ++k) {
        inside += in.data[index(l, k)];
        if (k - span >= 0) inside -= in.data[index(l, k - span)];
        if (inside == span) res.data[index(l, k - r)] = 1;
      }
    }
  };
  pass(m, rows, H, W, [W](int v, int u) { return static_cast<std::size_t>(v) * W + u; });
  pass(rows, out, W, H, [W](int u, int v) { return static_cast<std::size_t>(v) * W + u; });
  return out;
}

}  // namespace

OcclusionGraph buildOcclusionGraph(const Image<float>& depth, const Instances& instances,
                                   const Image<std::uint16_t>& owners, const OcclusionConfig& config) {
  const int W = depth.width;
  const std::size_t N = depth.pixels();
  if (owners.width != depth.width || owners.height != depth.height)
    throw std::invalid_argument("buildOcclusionGraph: the owner map and the depth image differ in size");
  for (const auto& inst : instances)
    if (inst.full.width != depth.width || inst.full.height != depth.height)
      throw std::invalid_argument("buildOcclusionGraph: a full mask and the depth image differ in size");

  std::vector<Mask> shaved;
  if (config.mask_margin_px > 0)
    for (const auto& inst : instances) shaved.push_back(eroded(inst.full, config.mask_margin_px));
  const auto full = [&](std::size_t i) -> const Mask& { return shaved.empty() ? instances[i].full : shaved[i]; };

  std::map<std::pair<int, int>, PairVotes> pairs;
  std::vector<int> here;
  for (std::size_t p = 0; p < N; ++p) {
    here.clear();
    for (std::size_t i = 0; i < instances.size(); ++i)
      if (full(i).data[p]) here.push_back(static_cast<int>(i));
    if (here.size() < 2) continue;
    const int owner = static_cast<int>(owners.data[p]) - 1;
    const int u = static_cast<int>(p % W), v = static_cast<int>(p / W);
    for (std::size_t a = 0; a < here.size(); ++a)
      for (std::size_t b = a + 1; b < here.size(); ++b) {
        PairVotes& votes = pairs[{here[a], here[b]}];
        ++votes.overlap;
        votes.u0 = std::min(votes.u0, u);
        votes.v0 = std::min(votes.v0, v);
        votes.u1 = std::max(votes.u1, u);
        votes.v1 = std::max(votes.v1, v);
        if (owner == here[a]) votes.front_depth[0].push_back(depth.data[p]);
        if (owner == here[b]) votes.front_depth[1].push_back(depth.data[p]);
      }
  }

  OcclusionGraph graph;
  graph.size = static_cast<int>(instances.size());
  for (const auto& [key, votes] : pairs) {
    const int na = static_cast<int>(votes.front_depth[0].size()), nb = static_cast<int>(votes.front_depth[1].size());
    const int total = na + nb;
    if (total < config.min_front_px) continue;
    bool a_front = na >= nb, ambiguous = false;
    const double minority = static_cast<double>(std::min(na, nb)) / total;
    if (minority > config.mutual_fraction) {
      // Mutual: the share nearer the camera belongs to the object on top.
      const double da = median(votes.front_depth[0]), db = median(votes.front_depth[1]);
      if (std::abs(da - db) < config.ambiguous_gap) ambiguous = true;
      else a_front = da < db;
    }
    const int front = a_front ? key.first : key.second, back = a_front ? key.second : key.first;
    OcclusionEdge edge;
    edge.occluder = front;
    edge.occludee = back;
    edge.overlap_px = votes.overlap;
    edge.occluder_front_px = a_front ? na : nb;
    edge.occludee_front_px = a_front ? nb : na;
    edge.ambiguous = ambiguous;
    const double front_depth = median(votes.front_depth[a_front ? 0 : 1]);
    const double back_depth = surfaceNear(depth, owners, instances[front].full, static_cast<std::uint16_t>(back + 1), votes,
                                          config.gap_margin_px);
    edge.depth_gap = back_depth - front_depth;  // NaN when the occludee shows no surface nearby
    if (edge.depth_gap < -config.ambiguous_gap) continue;
    graph.edges.push_back(edge);
  }
  return graph;
}

}  // namespace pilepick
