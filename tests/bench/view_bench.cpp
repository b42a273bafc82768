// `pilepick view` on two inputs, each against its floor measured in the same run:
//   demo       the main job's occupancy.ot (the demo scene perceived with the learned
//              masks) and its plan, 1280 x 960, four views: reading both files, the
//              layers, the Embree scene, four pictures, the sheet and its PNG bytes
//   large      a tree of over a million leaves written by OctoMap (a 4.8 x 4.8 m rolling
//              terrain at 5 mm, two voxels thick), the same four views
//   .../embree the floor: one Embree scene of the same blocks (six quads each, none left
//              out) built and cast once per pixel of the same four views, nothing shaded
//   build/release/tests/bench/view_bench
#include <cmath>
#include <filesystem>
#include <memory>

#include <embree3/rtcore.h>
#include <octomap/OcTree.h>

#include "pilepick/core/parallel.h"
#include "pilepick/occupancy/octree_file.h"
#include "pilepick/pipeline/perceive_job.h"
#include "pilepick/pipeline/perception_defaults.h"
#include "pilepick/pipeline/plan_job.h"
#include "pilepick/pipeline/view_job.h"
#include "pilepick/sensor/view_renderer.h"
#include "pilepick/viz/png.h"
#include "pilepick/viz/view_sheet.h"
#include "ratio_reporter.h"

using namespace pilepick;
namespace fs = std::filesystem;

namespace {

const std::string kSource = PILEPICK_SOURCE_DIR;
const std::vector<std::string> kViews{"top", "front", "side", "iso"};
constexpr int kWidth = 1280, kHeight = 960;

fs::path workDir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / "pilepick-view-bench";
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// The main job's perception and plan of the demo scene.
const ViewJob& demoJob() {
  static const ViewJob job = [] {
    PerceiveJob p;
    p.scene = kSource + "/datasets/scenes/demo.yaml";
    p.segmenter = "net";
    p.model = kSource + "/" + kPerceptionModel;
    p.catalog = kSource + "/configs/catalog.yaml";
    p.out = (workDir() / "perceive").string();
    runPerceiveJob(p);
    PlanJob plan;
    plan.decide.perception = p.out;
    plan.decide.perceive.catalog = p.catalog;
    plan.decide.target = "bowl";
    plan.decide.gripper = kSource + "/configs/gripper.yaml";
    for (const char* s : {"oracle", "net"})
      plan.decide.blocking_models[s] = kSource + "/datasets/models/blocking-" + std::string(s) + ".json";
    plan.planner = kSource + "/configs/planner.yaml";
    plan.out = (workDir() / "plan").string();
    runPlanJob(plan);
    ViewJob v;
    v.inputs = {p.out + "/occupancy.ot", plan.out + "/plan.json"};
    return v;
  }();
  return job;
}

// Terrain at 5 mm over 4.8 x 4.8 m, two voxels thick: a surface, as a mapped room or yard
// is, of 1.84 million voxels in over a million leaves.
const ViewJob& largeJob() {
  static const ViewJob job = [] {
    const double res = 0.005;
    octomap::OcTree tree(res);
    for (int x = 0; x < 960; ++x)
      for (int y = 0; y < 960; ++y) {
        // Slopes under one voxel per voxel: the two layers leave no crack to see through.
        const int h = static_cast<int>(40 + 18 * std::sin(x / 37.0) * std::cos(y / 53.0));
        for (int z = h - 1; z <= h; ++z)
          tree.updateNode(octomap::point3d((x + 0.5) * res, (y + 0.5) * res, (z + 0.5) * res), true, true);
      }
    tree.updateInnerOccupancy();
    const fs::path file = workDir() / "terrain.bt";
    tree.writeBinary(file.string());
    ViewJob v;
    v.inputs = {file.string()};
    return v;
  }();
  return job;
}

const ViewJob& jobOf(int which) { return which == 0 ? demoJob() : largeJob(); }

void BM_View(benchmark::State& state) {
  const ViewJob& job = jobOf(static_cast<int>(state.range(0)));
  std::size_t bytes = 0, blocks = 0;
  const OctreeContents tree = readOctreeFile(job.inputs.front());
  state.counters["leaves"] = static_cast<double>(tree.leaves);
  for (auto _ : state) {
    const ViewScene scene = loadViewScene(job);
    const std::string png = encodePng(renderViewSheet(scene, kViews, kWidth, kHeight));
    bytes = png.size();
    blocks = 0;
    for (const ViewLayer& l : scene.layers) blocks += l.blocks.size() + l.boxes.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["blocks"] = static_cast<double>(blocks);
  state.counters["png_kB"] = bytes / 1000.0;
}

// The floor: the same blocks as plain quads, one first-hit ray per pixel of the same views.
void BM_Embree(benchmark::State& state) {
  const ViewJob& job = jobOf(static_cast<int>(state.range(0)));
  const ViewScene scene = loadViewScene(job);
  std::vector<float> vertices;
  std::vector<unsigned> quads;
  const auto addBox = [&](const Eigen::Vector3f corner[8]) {
    static constexpr int kFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    const auto first = static_cast<unsigned>(vertices.size() / 3);
    for (int k = 0; k < 8; ++k) vertices.insert(vertices.end(), {corner[k].x(), corner[k].y(), corner[k].z()});
    for (const auto& f : kFaces)
      for (int i : f) quads.push_back(first + static_cast<unsigned>(i));
  };
  for (const ViewLayer& l : scene.layers) {
    for (const ViewBlock& b : l.blocks) {
      Eigen::Vector3f c[8];
      for (int k = 0; k < 8; ++k)
        c[k] = b.centre + 0.5f * Eigen::Vector3f(k & 1 ? b.size.x() : -b.size.x(), k & 2 ? b.size.y() : -b.size.y(),
                                                 k & 4 ? b.size.z() : -b.size.z());
      addBox(c);
    }
    for (const ViewBox& x : l.boxes) {
      Eigen::Vector3f c[8];
      for (int k = 0; k < 8; ++k)
        c[k] = (x.box.center + x.box.rotation * Eigen::Vector3d(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5)
                                                    .cwiseProduct(x.box.size))
                   .cast<float>();
      addBox(c);
    }
  }
  const SheetLayout layout = sheetLayout(kViews.size(), scene, kWidth, kHeight);
  const std::vector<CameraModel> cameras = standardViews(scene.bounds(), kViews, layout.tile_width, layout.tile_height);
  RTCDevice device = rtcNewDevice(nullptr);
  for (auto _ : state) {
    RTCScene s = rtcNewScene(device);
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_QUAD);
    std::copy(vertices.begin(), vertices.end(),
              static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), vertices.size() / 3)));
    std::copy(quads.begin(), quads.end(),
              static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4,
                                                             4 * sizeof(unsigned), quads.size() / 4)));
    rtcCommitGeometry(g);
    rtcAttachGeometry(s, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(s);
    float sum = 0;
    for (const CameraModel& c : cameras) {
      std::vector<float> t(static_cast<std::size_t>(c.width) * c.height);
      forEachIndex(static_cast<std::size_t>(c.height), 0, [&](std::size_t v) {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        for (int u = 0; u < c.width; ++u) {
          const Eigen::Vector3d d = c.pose.linear() * Eigen::Vector3d((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0);
          RTCRayHit rh;
          rh.ray.org_x = static_cast<float>(c.pose.translation().x());
          rh.ray.org_y = static_cast<float>(c.pose.translation().y());
          rh.ray.org_z = static_cast<float>(c.pose.translation().z());
          rh.ray.dir_x = static_cast<float>(d.x());
          rh.ray.dir_y = static_cast<float>(d.y());
          rh.ray.dir_z = static_cast<float>(d.z());
          rh.ray.tnear = 0;
          rh.ray.tfar = INFINITY;
          rh.ray.mask = ~0u;
          rh.ray.time = 0;
          rh.ray.flags = 0;
          rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
          rtcIntersect1(s, &ctx, &rh);
          t[v * c.width + u] = rh.ray.tfar;
        }
      });
      sum += t[t.size() / 2];
    }
    benchmark::DoNotOptimize(sum);
    rtcReleaseScene(s);
  }
  rtcReleaseDevice(device);
  state.counters["quads"] = static_cast<double>(quads.size() / 4);
}

}  // namespace

BENCHMARK(BM_View)->Name("demo/pilepick")->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Embree)->Name("demo/embree")->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_View)->Name("large/pilepick")->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_Embree)->Name("large/embree")->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  pilepick::bench::RatioReporter reporter({"embree"});
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
