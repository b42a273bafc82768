// Dataset generation per scene, stage by stage, at 640x480 with 12 objects on one
// thread: physics (drop and settle), render (one view with masks and RGB), write
// (BOP images, masks and JSON). `pilepick dataset generate` runs one scene per core.
//   build/release/tests/bench/dataset_bench
#include <filesystem>

#include <benchmark/benchmark.h>

#include "pilepick/core/random.h"
#include "pilepick/dataset/bop_writer.h"
#include "pilepick/physics/pile_simulator.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/sensor/depth_camera.h"

using namespace pilepick;

namespace {

const Catalog& catalog() {
  static const Catalog c = Catalog::load(PILEPICK_SOURCE_DIR "/configs/catalog.yaml");
  return c;
}

std::vector<std::string> classes() {
  std::vector<std::string> names;
  for (const auto& c : catalog().classes()) names.push_back(c.name);
  return names;
}

Scene pile(std::uint64_t seed) {
  Scene s;
  s.camera = defaultCamera(s.bin);
  s.objects = dropPile(s.bin, catalog(), drawClasses(classes(), 12, seed), seed).objects;
  return s;
}

void physics(benchmark::State& state) {
  std::uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(pile(seed++ % 8).objects.data());
  state.counters["scenes/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void render(benchmark::State& state) {
  const Scene s = pile(1);
  RenderOptions o;
  o.threads = 1;
  for (auto _ : state) benchmark::DoNotOptimize(renderScene(s, catalog(), o).depth.data.data());
  state.counters["scenes/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void write(benchmark::State& state) {
  const Scene s = pile(1);
  RenderOptions o;
  o.threads = 1;
  AnnotatedView view;
  view.frame = renderScene(s, catalog(), o);
  view.objects = annotate(view.frame, s.objects, 0.0075);
  const auto dir = std::filesystem::temp_directory_path() / "pilepick-dataset-bench";
  for (auto _ : state) benchmark::DoNotOptimize(writeBopScene(dir, "train/000000", 0, {view}, 0).size());
  std::filesystem::remove_all(dir);
  state.counters["scenes/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(physics)->Name("scene/physics")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(16);
BENCHMARK(render)->Name("scene/render")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(write)->Name("scene/write")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
