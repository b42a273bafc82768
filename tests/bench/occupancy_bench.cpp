// The projective occupancy update against plain OctoMap ray insertion of the same depth
// image (the reference), on the demo scene rendered at 640 x 480, bounds = the bin and
// 0.25 m above its floor. Arguments are the voxel edge in millimetres. "projective" is
// the dense classification that queries use, "projective_octree" adds building the pruned
// OcTree that writeBt writes; the agreement counter compares with the reference's states.
//   build/release/tests/bench/occupancy_bench            (BENCH_THREADS=1 for one core)
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <thread>

#include "pilepick/occupancy/occupancy_map.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/sensor/depth_camera.h"
#include "ratio_reporter.h"

using namespace pilepick;

namespace {

struct Input {
  Frame frame;
  Bounds3 bounds;
};

const Input& input() {
  static const Input in = [] {
    const Catalog catalog = Catalog::load(PILEPICK_SOURCE_DIR "/configs/catalog.yaml");
    const Scene scene = loadScene(PILEPICK_SOURCE_DIR "/datasets/scenes/demo.yaml", catalog);
    RenderOptions o;
    o.rgb = false;  // the visible-instance map gives the labels
    Input r{renderScene(scene, catalog, o), {}};
    // The bin's outer walls and 0.25 m above its floor (the bin stands unrotated at the origin).
    const Eigen::Vector3d c = scene.bin.pose.translation();
    const Eigen::Vector2d half = 0.5 * scene.bin.inner_size + Eigen::Vector2d::Constant(scene.bin.wall_thickness);
    r.bounds.min = c + Eigen::Vector3d(-half.x(), -half.y(), 0);
    r.bounds.max = c + Eigen::Vector3d(half.x(), half.y(), 0.25);
    return r;
  }();
  return in;
}

// All cores, or BENCH_THREADS.
int threads() {
  static const int n = std::getenv("BENCH_THREADS") ? std::atoi(std::getenv("BENCH_THREADS"))
                                                     : static_cast<int>(std::thread::hardware_concurrency());
  return n;
}

OccupancyConfig config(const benchmark::State& state, int thread_count) {
  OccupancyConfig c;
  c.resolution = static_cast<double>(state.range(0)) * 1e-3;
  c.threads = thread_count;
  return c;
}

// The reference map per resolution, computed once (it takes seconds).
const OccupancyMap& reference(int millimetres) {
  static std::map<int, std::optional<OccupancyMap>> cache;
  auto& slot = cache[millimetres];
  if (!slot) {
    OccupancyConfig c;
    c.resolution = millimetres * 1e-3;
    slot = OccupancyMap::fromRayInsertion(input().frame.depth, input().frame.camera, input().bounds, c);
  }
  return *slot;
}

void setCounters(benchmark::State& state, const OccupancyMap& m) {
  const OccupancyMap::Counts c = m.counts();
  state.counters["voxels"] = static_cast<double>(m.voxels());
  state.counters["occupied"] = static_cast<double>(c.occupied);
  state.counters["free"] = static_cast<double>(c.free);
  state.counters["unknown"] = static_cast<double>(c.unknown);
  state.counters["agreement"] = OccupancyMap::agreement(m, reference(static_cast<int>(state.range(0))));
}

void rayInsertion(benchmark::State& state) {
  const Input& in = input();
  std::optional<OccupancyMap> m;
  for (auto _ : state) {
    m = OccupancyMap::fromRayInsertion(in.frame.depth, in.frame.camera, in.bounds, config(state, 0));
    benchmark::DoNotOptimize(m->voxels());
  }
  setCounters(state, *m);
}

void projective(benchmark::State& state, bool octree, bool one_core) {
  const Input& in = input();
  const OccupancyConfig c = config(state, one_core ? 1 : threads());
  std::optional<OccupancyMap> m;
  for (auto _ : state) {
    m = OccupancyMap::fromDepth(in.frame.depth, in.frame.camera, in.frame.visible, in.bounds, c);
    if (octree) benchmark::DoNotOptimize(m->octreeSize());
    benchmark::DoNotOptimize(m->voxels());
  }
  setCounters(state, *m);
  state.counters["octree_nodes"] = static_cast<double>(m->octreeSize());
}

}  // namespace

BENCHMARK(rayInsertion)->Name("occupancy/ray_insertion")->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(projective, classify, false, false)->Name("occupancy/projective")->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(projective, octree, true, false)->Name("occupancy/projective_octree")->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(projective, one_core, false, true)->Name("occupancy/projective_one_core")->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  pilepick::bench::RatioReporter reporter({"ray_insertion"});
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
}
