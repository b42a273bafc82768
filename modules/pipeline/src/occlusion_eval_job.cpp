#include "pilepick/pipeline/occlusion_eval_job.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "pilepick/core/error.h"
#include "pilepick/core/parallel.h"
#include "pilepick/core/progress.h"
#include "pilepick/dataset/coco_amodal_reader.h"
#include "pilepick/fusion/occlusion_builder.h"
#include "pilepick/fusion/surface_ownership.h"
#include "pilepick/pipeline/perceive_job.h"
#include "pilepick/segment/net_segmenter.h"
#include "mask_matching.h"

namespace pilepick {
OcclusionTally evaluateOcclusion(const OcclusionEvalJob& job) {
  const std::vector<GtImage> images = readCocoAmodal(job.ground_truth);
  const std::string root = std::filesystem::path(job.ground_truth).parent_path().string();
  const int count = job.limit > 0 ? std::min<int>(job.limit, static_cast<int>(images.size())) : static_cast<int>(images.size());
  for (int n = 0; n < count; ++n)
    if (images[n].depth_file_name.empty())
      throw InputError(job.ground_truth, "images[" + std::to_string(n) + "].depth_file_name", "missing: depth is needed");
  std::unique_ptr<NetSegmenter> net;
  if (job.segmenter == "net") {
    // The net exactly as perception runs it: that is what the graph is scored for.
    PerceiveJob perception;
    perception.model = job.model;
    perception.score_threshold = job.score_threshold;
    perception.mask_threshold = job.mask_threshold;
    net = perceptionNet(perception);
  } else if (job.segmenter != "oracle") {
    throw InputError("--segmenter", "", "unknown segmenter '" + job.segmenter + "' (oracle, net)");
  }
  // Images run in parallel; their tallies are summed in image order afterwards.
  std::vector<OcclusionTally> tallies(static_cast<std::size_t>(count));
  Progress progress("images", tallies.size(), count < 10);
  forEachIndex(tallies.size(), job.threads, [&](std::size_t n) {
    const GtImage& image = images[n];
    const Image<float> depth = loadDepth(image, root);
    Instances truth;
    Image<std::uint16_t> true_owner(depth.width, depth.height, 1, 0);
    for (const GtObject& o : image.objects) {
      const Mask visible = decodeRle(o.visible);
      if (countPixels(visible) == 0) continue;  // nothing to see: no segmenter can know it
      Instance inst;
      inst.class_id = o.class_id;
      inst.full = decodeRle(o.full);
      inst.box = boundingBox(inst.full);
      for (std::size_t p = 0; p < visible.pixels(); ++p)
        if (visible.data[p]) true_owner.data[p] = static_cast<std::uint16_t>(truth.size() + 1);
      truth.push_back(std::move(inst));
    }
    const OcclusionGraph true_graph = buildOcclusionGraph(depth, truth, true_owner);

    Instances predicted;
    std::vector<int> match;
    if (net) {
      const Image<std::uint8_t> rgb = loadRgb(image, root);
      SegmentInput in;
      in.rgb = &rgb;
      in.depth = &depth;
      in.image_id = image.id;
      predicted = net->segment(in);
      std::vector<const Mask*> truth_masks;
      for (const auto& inst : truth) truth_masks.push_back(&inst.full);
      match = matchByIou(predicted, truth_masks);
    } else {
      predicted = truth;
      for (std::size_t k = 0; k < truth.size(); ++k) match.push_back(static_cast<int>(k));
    }
    const Image<std::uint16_t> owners = assignSurfaces(depth, predicted);
    OcclusionConfig graph_config;
    if (net) graph_config.mask_margin_px = kPredictedMaskMargin;
    OcclusionTally t = scoreOcclusion(buildOcclusionGraph(depth, predicted, owners, graph_config), true_graph, match);
    if (!net)
      for (std::size_t p = 0; p < depth.pixels(); ++p) {
        int covering = 0;
        for (const auto& inst : truth) covering += inst.full.data[p];
        if (covering < 2 || !std::isfinite(depth.data[p])) continue;
        ++t.overlap_pixels;
        t.owned_correctly += owners.data[p] == true_owner.data[p];
      }
    tallies[n] = t;
    progress.tick();
  });
  progress.finish();
  OcclusionTally total;
  for (const OcclusionTally& t : tallies) total += t;
  return total;
}

}  // namespace pilepick
