// Fusion of the default scene (640 x 480, 11 visible instances, full masks only) into
// segments and the occlusion graph, stage by stage, and the class meshes fitted to those
// segments (what the learned blocking judge weighs next). The reference is what a plain PCL
// pipeline spends on one step of it: pcl::StatisticalOutlierRemoval (k-d tree, k = 8) over
// the same segments' points, which fusion replaces by the same criterion on the organized
// neighbourhood.
//   build/release/tests/bench/fusion_bench
#include <map>

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_types.h>

#include "pilepick/decision/shape_fit.h"
#include "pilepick/fusion/fusion.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/sensor/depth_camera.h"
#include "ratio_reporter.h"

using namespace pilepick;

namespace {

struct Input {
  Frame frame;
  Instances instances;
  Image<float> depth;
  Image<std::uint16_t> owners;
  std::map<int, Eigen::Vector3d> class_size;
  std::map<int, TriangleMesh> meshes;
  BinGeometry bin;
};

const Input& input() {
  static const Input in = [] {
    const Catalog catalog = Catalog::load(PILEPICK_SOURCE_DIR "/configs/catalog.yaml");
    Input r;
    const Scene scene = loadScene(PILEPICK_SOURCE_DIR "/datasets/scenes/demo.yaml", catalog);
    r.frame = renderScene(scene, catalog);
    for (const ObjectClass& c : catalog.classes()) r.meshes.emplace(c.id, c.mesh);
    r.bin.inner_size = scene.bin.inner_size;
    r.bin.wall_height = scene.bin.wall_height;
    r.bin.wall_thickness = scene.bin.wall_thickness;
    r.bin.pose = scene.bin.pose;
    for (std::size_t i = 0; i < r.frame.objects.size(); ++i) {
      if (countPixels(r.frame.visibleMask(i)) == 0) continue;
      Instance inst;
      inst.class_id = r.frame.objects[i].class_id;
      inst.full = r.frame.objects[i].full;
      r.instances.push_back(inst);
    }
    r.class_size = catalog.sizes();
    r.depth = depthOfCloud(r.frame.cloud);
    r.owners = assignSurfaces(r.depth, r.instances);
    return r;
  }();
  return in;
}

void fusion(benchmark::State& state) {
  const Input& in = input();
  FusionConfig config;
  config.segments.class_size = in.class_size;
  for (auto _ : state) benchmark::DoNotOptimize(fuse(in.frame.cloud, in.frame.camera, in.instances, {}, config));
  state.counters["instances"] = static_cast<double>(in.instances.size());
}

// As perceive fuses the learned masks: each may claim 8 pixels beyond its edge, off the
// floor and the walls (mask_reach.h).
void fusionReaching(benchmark::State& state) {
  const Input& in = input();
  FusionConfig config;
  config.segments.class_size = in.class_size;
  config.segments.support_height = in.bin.pose.translation().z();
  config.mask_reach_px = 8;
  OrientedBox inside;
  inside.center = in.bin.pose * Eigen::Vector3d(0, 0, in.bin.wall_height / 2 + 0.05);
  inside.rotation = Eigen::Quaterniond(in.bin.pose.linear());
  inside.size = {in.bin.inner_size.x() - 0.006, in.bin.inner_size.y() - 0.006, in.bin.wall_height + 0.1};
  config.objects_region = inside;
  for (auto _ : state) benchmark::DoNotOptimize(fuse(in.frame.cloud, in.frame.camera, in.instances, {}, config));
}

void ownership(benchmark::State& state) {
  const Input& in = input();
  for (auto _ : state) benchmark::DoNotOptimize(assignSurfaces(in.depth, in.instances));
}

void parts(benchmark::State& state) {
  const Input& in = input();
  for (auto _ : state) {
    Image<std::uint16_t> owners = in.owners;
    benchmark::DoNotOptimize(dropOversizedParts(owners, in.frame.cloud, in.instances, in.class_size));
  }
}

void segments(benchmark::State& state) {
  const Input& in = input();
  for (auto _ : state) benchmark::DoNotOptimize(buildSegments(in.frame.cloud, in.frame.camera, in.instances, in.owners, {}));
}

void graph(benchmark::State& state) {
  const Input& in = input();
  for (auto _ : state) benchmark::DoNotOptimize(buildOcclusionGraph(in.depth, in.instances, in.owners));
}

void shapeFit(benchmark::State& state) {
  const Input& in = input();
  FusionConfig config;
  config.segments.class_size = in.class_size;
  const Fusion f = fuse(in.frame.cloud, in.frame.camera, in.instances, {}, config);
  // The fitter is made once per run, its class models on first use: warm them up.
  const ShapeFitter fitter(in.meshes);
  const CameraView view{&in.frame.camera, &f.depth};
  fitter.fitAll(f.segments, view, &in.bin);
  for (auto _ : state) benchmark::DoNotOptimize(fitter.fitAll(f.segments, view, &in.bin));
  state.counters["segments"] = static_cast<double>(f.segments.size());
}

void pclOutlierRemoval(benchmark::State& state) {
  const Input& in = input();
  std::map<int, pcl::PointCloud<pcl::PointXYZ>::Ptr> clouds;
  std::size_t points = 0;
  for (std::size_t p = 0; p < in.owners.pixels(); ++p) {
    if (!in.owners.data[p] || !std::isfinite(in.depth.data[p])) continue;
    auto& c = clouds[in.owners.data[p]];
    if (!c) c.reset(new pcl::PointCloud<pcl::PointXYZ>);
    c->push_back({in.frame.cloud.data[3 * p], in.frame.cloud.data[3 * p + 1], in.frame.cloud.data[3 * p + 2]});
    ++points;
  }
  for (auto _ : state)
    for (auto& [label, cloud] : clouds) {
      pcl::PointCloud<pcl::PointXYZ> kept;
      pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
      sor.setInputCloud(cloud);
      sor.setMeanK(8);
      sor.setStddevMulThresh(2.5);
      sor.filter(kept);
      benchmark::DoNotOptimize(kept.size());
    }
  state.counters["points"] = static_cast<double>(points);
}

}  // namespace

BENCHMARK(fusion)->Name("fusion/all")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(fusionReaching)->Name("fusion/all_reaching")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(ownership)->Name("fusion/ownership")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(parts)->Name("fusion/parts")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(segments)->Name("fusion/segments")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(graph)->Name("fusion/graph")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(shapeFit)->Name("fusion/shape_fit")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(pclOutlierRemoval)->Name("fusion/pcl_outlier_removal")->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  pilepick::bench::RatioReporter reporter({"pcl_outlier_removal"});
  benchmark::RunSpecifiedBenchmarks(&reporter);
  return 0;
}
