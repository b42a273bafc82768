// Perception folders: what `pilepick perceive` writes for a small scene (a soda can lying
// across a chips can, a 48 x 36 camera); each input edits one of the files the reader
// takes (segments.json, occlusion.json, segments.pcd, occupancy.bt, cloud.pcd), see
// TemplateFolder.
#include "fuzz_file.h"
#include "pilepick/pipeline/perceive_job.h"
#include "pilepick/pipeline/perception_reader.h"

namespace {

const char* kScene = R"(seed: 1
bin: {inner_size: [0.40, 0.30], wall_height: 0.15, wall_thickness: 0.01}
camera: {width: 48, height: 36, fx: 46, fy: 46, cx: 24, cy: 18, near: 0.3, far: 1.5,
         pose: {position: [0.0, -0.05, 0.60], look_at: [0.0, 0.0, 0.0]}}
objects:
  - class: chips_can
    pose: {position: [0.0, 0.11, 0.0375], quaternion: [0.7071068, 0, 0.7071068, 0]}
  - class: soda_can
    pose: {position: [-0.05, 0.087, 0.108], quaternion: [0.7071068, 0.7071068, 0, 0]}
)";

pilepick::fuzz::TemplateFolder makeFolder() {
  const auto root = pilepick::fuzz::freshFolder("perception");
  const std::string scene = (root / "scene.yaml").string(), out = (root / "perceived").string();
  pilepick::fuzz::writeBytes(scene, kScene);
  const pilepick::Catalog catalog = pilepick::Catalog::load(PILEPICK_SOURCE_DIR "/configs/catalog.yaml");
  pilepick::PerceiveJob job;
  job.scene = scene;
  job.segmenter = "oracle";
  const pilepick::Perception p = pilepick::perceive(job, catalog);
  pilepick::writePerception(p, pilepick::occupancyOf(p, job.resolution), out);
  return {out, {"segments.json", "occlusion.json", "segments.pcd", "occupancy.bt", "cloud.pcd"}};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static pilepick::fuzz::TemplateFolder folder = makeFolder();
  return folder.run(data, size, [] { pilepick::readPerceptionFolder(folder.root().string()); });
}
