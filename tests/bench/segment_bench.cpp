// The learned segmenter on a 640x480 RGB-D frame of the demo scene, on both cores: the
// whole segment() call (resize, network, decoding, mask pasting) with one view, with the
// left-right mirror image averaged in (the default) and with all four mirror views, with the
// two views of the model perception runs (a seen head that sees the pixels), beside
// one forward pass alone, measured in the same run; a second look for a wanted class, by
// running the network again or by decoding its pass again; and the look on a found target.
//   build/release/tests/bench/segment_bench
#include <algorithm>

#include <benchmark/benchmark.h>

#include "center_mask_net.h"
#include "pilepick/core/resize.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/segment/net_segmenter.h"
#include "pilepick/sensor/depth_camera.h"
#include "ratio_reporter.h"

using namespace pilepick;

namespace {

const char* kModel = PILEPICK_SOURCE_DIR "/datasets/models/full.pt";
// The model perception runs: its seen head, which also looks at the pixels, adds a mask per detection.
const char* kSeenModel = PILEPICK_SOURCE_DIR "/datasets/models/pick-arranged.pt";

const Frame& frame() {
  static const Frame f = [] {
    const Catalog catalog = Catalog::load(PILEPICK_SOURCE_DIR "/configs/catalog.yaml");
    return renderScene(loadScene(PILEPICK_SOURCE_DIR "/datasets/scenes/demo.yaml", catalog), catalog);
  }();
  return f;
}

void forwardOnly(benchmark::State& state) {
  net::CenterMaskNet model = net::loadModel(kModel);
  torch::set_num_threads(2);  // as NetSegmenter runs it
  const Image<std::uint8_t> rgb = resizeRgb(frame().rgb, model->shape.input_width, model->shape.input_height);
  const Image<float> depth = resizeDepth(frame().depth, model->shape.input_width, model->shape.input_height);
  torch::NoGradGuard no_grad;
  const torch::Tensor x = net::inputTensor(model->shape, &rgb, &depth);
  model->forward(x);  // warm-up: oneDNN prepares its kernels on the first call
  for (auto _ : state) benchmark::DoNotOptimize(model->forward(x).heatmap.data_ptr());
}

void segmentFrame(benchmark::State& state, int views, const char* model = kModel) {
  NetDecode decode;
  decode.views = views;
  NetSegmenter net(model, decode);
  std::size_t found = net.segment({&frame().rgb, &frame().depth, 0}).size();  // warm-up
  for (auto _ : state) found = net.segment({&frame().rgb, &frame().depth, 0}).size();
  state.counters["instances"] = static_cast<double>(found);
}

// Perception looking for a bowl: the plain decode, then the bowl's fainter detections too.
int bowl() {
  static const int id = Catalog::load(PILEPICK_SOURCE_DIR "/configs/catalog.yaml").find("bowl")->id;
  return id;
}

void secondLookRunAgain(benchmark::State& state) {
  NetSegmenter net(kModel);
  net.segment({&frame().rgb, &frame().depth, 0});  // warm-up
  for (auto _ : state) {
    benchmark::DoNotOptimize(net.segment({&frame().rgb, &frame().depth, 0}).size());
    benchmark::DoNotOptimize(net.segment({&frame().rgb, &frame().depth, 0, bowl()}).size());
  }
}

void secondLookDecodeAgain(benchmark::State& state) {
  NetSegmenter net(kModel);
  net.segment({&frame().rgb, &frame().depth, 0});  // warm-up
  for (auto _ : state) {
    const auto pass = net.forward({&frame().rgb, &frame().depth, 0});
    benchmark::DoNotOptimize(net.decode(*pass, 0).size());
    benchmark::DoNotOptimize(net.decode(*pass, bowl()).size());
  }
}

// The model perception runs, with the bowl found: its pass decoded as segment() does, then
// every class down to 0.1 inside the bowl's box, for what lies on it (the look on the target).
void lookOnTarget(benchmark::State& state) {
  NetSegmenter net(kSeenModel);
  net.segment({&frame().rgb, &frame().depth, 0});  // warm-up
  std::size_t fainter = 0;
  for (auto _ : state) {
    const auto pass = net.forward({&frame().rgb, &frame().depth, 0});
    const Instances decoded = net.decode(*pass, 0);
    const auto target = std::find_if(decoded.begin(), decoded.end(), [](const Instance& i) { return i.class_id == bowl(); });
    if (target == decoded.end()) {
      state.SkipWithError("no bowl found");
      return;
    }
    fainter = net.fainter(*pass, decoded, 0.1f, target->box).size();
  }
  state.counters["instances"] = static_cast<double>(fainter);
}

}  // namespace

BENCHMARK(forwardOnly)->Name("segment/network_forward")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(segmentFrame, one, 1)->Name("segment/segment_640x480_one_view")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(segmentFrame, two, 2)->Name("segment/segment_640x480_two_views")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(segmentFrame, seen, 2, kSeenModel)->Name("segment/segment_640x480_two_views_seen_head_with_pixels")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(segmentFrame, four, 4)->Name("segment/segment_640x480_four_views")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(secondLookRunAgain)->Name("segment/second_look_network_again")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(secondLookDecodeAgain)->Name("segment/second_look_decoded_again")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(lookOnTarget)->Name("segment/seen_head_with_pixels_and_a_look_on_the_target")->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  pilepick::bench::RatioReporter reporter({"network_forward"});
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
}
