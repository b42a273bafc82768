// The synthetic camera against a bare Embree loop over the same rays and threads:
// depth only, and depth + visible map + every object's full mask from one traversal.
//   build/release/tests/bench/render_bench            (BENCH_THREADS=1 for one core)
#include <cstdlib>
#include <map>
#include <memory>
#include <thread>

#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/sensor/depth_camera.h"
#include "ratio_reporter.h"

using namespace pilepick;

namespace {

// The demo scene with its objects repeated `copies` times, each copy raised and shifted,
// so the pass can be timed at 12, 24 and 48 objects.
const DepthCamera& camera(int copies) {
  static std::map<int, std::unique_ptr<DepthCamera>> cache;
  auto& slot = cache[copies];
  if (!slot) {
    const Catalog catalog = Catalog::load(PILEPICK_SOURCE_DIR "/configs/catalog.yaml");
    Scene scene = loadScene(PILEPICK_SOURCE_DIR "/datasets/scenes/demo.yaml", catalog);
    const std::vector<SceneObject> base = scene.objects;
    for (int k = 1; k < copies; ++k)
      for (SceneObject o : base) {
        o.pose.translation() += Eigen::Vector3d(0.01 * k, -0.01 * k, 0.045 * k);
        scene.objects.push_back(o);
      }
    slot = std::make_unique<DepthCamera>(scene.camera, bodiesOf(scene, catalog));
  }
  return *slot;
}

// All cores, or BENCH_THREADS; the references always get the same count.
int threads() {
  static const int n = std::getenv("BENCH_THREADS") ? std::atoi(std::getenv("BENCH_THREADS"))
                                                     : static_cast<int>(std::thread::hardware_concurrency());
  return n;
}

void setCounters(benchmark::State& state) {
  const CameraModel& c = camera(static_cast<int>(state.range(0))).camera();
  state.counters["Mrays/s"] = benchmark::Counter(static_cast<double>(c.width) * c.height * state.iterations() / 1e6,
                                                 benchmark::Counter::kIsRate);
  state.counters["objects"] = static_cast<double>(12 * state.range(0));
}

void bareIntersect(benchmark::State& state, bool packets) {
  const DepthCamera& cam = camera(static_cast<int>(state.range(0)));
  std::vector<float> t;
  for (auto _ : state) {
    cam.castBare(t, threads(), packets);
    benchmark::DoNotOptimize(t.data());
  }
  setCounters(state);
}

void render(benchmark::State& state, bool masks, bool rgb) {
  const DepthCamera& cam = camera(static_cast<int>(state.range(0)));
  RenderOptions o;
  o.masks = masks;
  o.rgb = rgb;
  o.threads = threads();
  Frame f;  // reused, as the bare loop reuses its buffer
  for (auto _ : state) {
    cam.render(o, f);
    benchmark::DoNotOptimize(f.depth.data.data());
  }
  setCounters(state);
}

}  // namespace

BENCHMARK_CAPTURE(bareIntersect, single, false)->Name("render/bare_rtcIntersect1")->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(bareIntersect, packets, true)->Name("render/bare_rtcIntersect16")->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(render, depth, false, false)->Name("render/depth_only")->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(render, masks, true, false)->Name("render/depth_visible_full_masks")->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(render, all, true, true)->Name("render/everything_with_rgb")->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  pilepick::bench::RatioReporter reporter({"bare_rtcIntersect1", "bare_rtcIntersect16"});
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
}
