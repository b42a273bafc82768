// pilepick perceive SCENE.yaml | --cloud X.pcd | --depth D.png [--rgb C.png] | --bop DIR --scene N --image M
//                  [--camera cam.yaml|scene_camera.json] [--masks M] --segmenter S [--target CLASS] --out DIR
#include <iostream>
#include <memory>

#include "commands.h"
#include "pilepick/pipeline/decide_job.h"
#include "pilepick/pipeline/perceive_job.h"

namespace pilepick::cli {

void addPerceive(CLI::App& app) {
  auto job = std::make_shared<PerceiveJob>();
  job->catalog = defaultCatalog();
  job->model = defaultModel();
  CLI::App* cmd = app.add_subcommand("perceive", "3D segments, occlusion graph and occupancy of a scene or a recorded cloud");
  cmd->add_option("scene", job->scene, "Scene YAML (rendered by the synthetic camera)");
  cmd->add_option("--cloud", job->recorded.cloud, "Recorded cloud (PCD); an unorganized one needs --camera to be projected");
  cmd->add_option("--cloud-frame", job->recorded.cloud_frame, "Frame of an unorganized cloud's points: camera | world")->capture_default_str();
  cmd->add_option("--depth", job->recorded.depth, "Recorded 16-bit depth image (PNG, millimetres unless --depth-scale)");
  cmd->add_option("--rgb", job->recorded.rgb, "Colour image of the depth camera (same size), or of --rgb-camera");
  cmd->add_option("--rgb-camera", job->recorded.rgb_camera, "Camera file of another colour camera (with its pose): colour registered to depth");
  cmd->add_option("--depth-scale", job->recorded.depth_scale, "Millimetres per depth unit (default: the camera file's, else 1)");
  cmd->add_option("--bop", job->recorded.bop, "BOP split folder (scene folders 000000, ...): perceive one of its images");
  cmd->add_option("--scene", job->recorded.scene, "With --bop: scene id");
  cmd->add_option("--image", job->recorded.image, "With --bop: image id; with a scene_camera.json: its entry");
  cmd->add_option("--camera", job->recorded.camera,
                  "Camera YAML or BOP scene_camera.json (default for clouds: intrinsics fitted from the points)");
  cmd->add_option("--masks", job->masks, "COCO results JSON or a folder of mask PNGs (NAME_CLASS.png)");
  cmd->add_option("--segmenter", job->segmenter,
                  "oracle | net | file | cluster (default: oracle for scenes, file with --masks, else cluster)")
      ->check(CLI::IsMember({"oracle", "net", "file", "cluster"}));
  cmd->add_option("--model", job->model, "Model file of the net segmenter (FILE,FILE...: an ensemble)")->capture_default_str();
  cmd->add_option("--score", job->score_threshold, "Lowest score kept")->capture_default_str();
  cmd->add_option("--mask-threshold", job->mask_threshold, "Net only: full-mask probability where a mask ends")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 0.99));
  cmd->add_option("--mask-reach", job->mask_reach,
                  "Net only: pixels beyond its full mask a mask may still own seen surface (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 50));
  cmd->add_option("--resolution", job->resolution, "Occupancy voxel edge (m)")->capture_default_str()->check(CLI::Range(0.001, 0.1));
  cmd->add_option("--mask-margin", job->mask_margin,
                  "Pixels shaved off full masks before the occlusion vote (default: 3 for net, 0 otherwise)")
      ->check(CLI::Range(0, 50));
  auto target = std::make_shared<std::string>();
  cmd->add_option("--target", *target,
                  "Class the robot came for: net only, the net looks again for it and keeps the faint detections "
                  "lying on it, as decide does");
  cmd->add_option("--catalog", job->catalog, "Object catalog (YAML)")->capture_default_str();
  cmd->add_option("--out", job->out, "Output folder")->required();
  cmd->callback([job, target] {
    const Catalog catalog = Catalog::load(job->catalog);
    if (!target->empty()) job->wanted_class = targetOf(catalog, *target).class_id;
    const int n = runPerceiveJob(*job, catalog);
    std::cout << "perceived " << n << " segments -> " << job->out << "/segments.json\n";
  });
}

}  // namespace pilepick::cli
