// The grasps of every segment of the default scene (640 x 480, seen through the oracle
// masks) as the decision estimates them for its learned judge each step: the jaws' and the
// suction cup's candidates, checked against the frame's occupancy, on one thread. The
// reference is what a plain PCL pipeline spends on the suction cup's own question, the plane
// of the patch a cup's radius around each point: pcl::NormalEstimation (k-d tree, radius
// 15 mm) over the same segments' points.
//   build/release/tests/bench/decision_bench
#include <optional>
#include <vector>

#include <pcl/features/normal_3d.h>
#include <pcl/point_types.h>

#include "pilepick/config/gripper_config.h"
#include "pilepick/decision/grasp_ways.h"
#include "pilepick/occupancy/occupancy_map.h"
#include "pilepick/pipeline/decide_job.h"
#include "pilepick/pipeline/perceive_job.h"
#include "pilepick/scene/catalog.h"
#include "ratio_reporter.h"

using namespace pilepick;

namespace {

struct Input {
  Perception perception;
  std::optional<OccupancyMap> occupancy;
  GripperModel gripper;
  BinGeometry bin;
};

const Input& input() {
  static const Input in = [] {
    const Catalog catalog = Catalog::load(PILEPICK_SOURCE_DIR "/configs/catalog.yaml");
    PerceiveJob job;
    job.scene = PILEPICK_SOURCE_DIR "/datasets/scenes/demo.yaml";
    job.segmenter = "oracle";
    job.catalog = PILEPICK_SOURCE_DIR "/configs/catalog.yaml";
    Input r;
    r.perception = perceive(job, catalog);
    r.occupancy.emplace(occupancyOf(r.perception, job.resolution));
    r.gripper = loadGripperConfig(PILEPICK_SOURCE_DIR "/configs/gripper.yaml");
    r.bin = binGeometry(*r.perception.bin);
    return r;
  }();
  return in;
}

void graspsOf(benchmark::State& state, const GripperModel& gripper) {
  const Input& in = input();
  const Segments& segments = in.perception.fusion.segments;
  const GraspEstimator estimator(gripper, in.bin);
  for (auto _ : state) {
    const GraspWays ways = graspWays(segments, estimator, *in.occupancy, 1);
    benchmark::DoNotOptimize(ways);
  }
  std::size_t candidates = 0;
  for (std::size_t i = 0; i < segments.size(); ++i)
    candidates += estimator.estimate(segments[i], static_cast<int>(i), &*in.occupancy).size();
  state.counters["segments"] = static_cast<double>(segments.size());
  state.counters["candidates"] = static_cast<double>(candidates);
}

void jawsAndCup(benchmark::State& state) { graspsOf(state, input().gripper); }

void jawsOnly(benchmark::State& state) {
  GripperModel jaws = input().gripper;
  jaws.suction = SuctionCup{};
  graspsOf(state, jaws);
}

void pclNormals(benchmark::State& state) {
  const Input& in = input();
  std::vector<pcl::PointCloud<pcl::PointXYZ>::Ptr> clouds;
  std::size_t points = 0;
  for (const Segment& s : in.perception.fusion.segments) {
    clouds.emplace_back(new pcl::PointCloud<pcl::PointXYZ>);
    for (const auto& p : s.points)
      if (p.allFinite()) clouds.back()->push_back({p.x(), p.y(), p.z()}), ++points;
  }
  for (auto _ : state)
    for (const auto& cloud : clouds) {
      pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
      ne.setInputCloud(cloud);
      ne.setRadiusSearch(0.5 * in.gripper.suction.diameter);
      pcl::PointCloud<pcl::Normal> normals;
      ne.compute(normals);
      benchmark::DoNotOptimize(normals.size());
    }
  state.counters["points"] = static_cast<double>(points);
}

}  // namespace

BENCHMARK(jawsAndCup)->Name("grasps/jaws_and_cup")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(jawsOnly)->Name("grasps/jaws_only")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(pclNormals)->Name("grasps/pcl_normals")->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  pilepick::bench::RatioReporter reporter({"pcl_normals"});
  benchmark::RunSpecifiedBenchmarks(&reporter);
  return 0;
}
