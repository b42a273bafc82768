#include "pilepick/pipeline/recorded_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "json_reader.h"
#include "pilepick/config/yaml_field.h"
#include "pilepick/core/error.h"
#include "pilepick/core/file_names.h"
#include "pilepick/fusion/pcd_reader.h"
#include "pilepick/fusion/recorded_cloud.h"
#include "pilepick/scene/scene.h"
#include "pilepick/viz/png.h"

namespace pilepick {
namespace {

namespace fs = std::filesystem;
using json_reader::json;

constexpr long kMaxSide = 8192;

struct CameraFile {
  CameraModel camera;
  bool sized = false;        // width and height given
  bool pose = false;         // world pose given
  double depth_scale = 1;    // mm per depth unit
};

// A camera YAML for recorded data: the intrinsics must be there, not defaulted.
CameraFile readCameraYaml(const std::string& path) {
  const yaml::Field root = yaml::Field::load(path);
  for (const char* key : {"width", "height", "fx", "fy", "cx", "cy"}) root.require(key);
  CameraFile f;
  f.camera = loadCamera(path);
  f.sized = true;
  f.pose = root.has("pose");
  return f;
}

double finiteNumber(const json& v, const std::string& file, const std::string& field) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) throw InputError(file, field, "must be a finite number");
  return v.get<double>();
}

// One entry of a BOP scene_camera.json: cam_K, depth_scale, and the pose when given.
CameraFile readSceneCamera(const std::string& path, int image) {
  const json all = json_reader::readJson(path);
  if (!all.is_object() || all.empty()) throw InputError(path, "", "holds no camera entry");
  std::string key;
  if (image >= 0) {
    key = std::to_string(image);
    if (!all.contains(key)) throw InputError(path, key, "no camera entry for image " + key);
  } else if (all.size() == 1) {
    key = all.begin().key();
  } else {
    throw InputError(path, "", "holds " + std::to_string(all.size()) + " camera entries: give --image to choose one");
  }
  const json& e = all[key];
  const json_reader::Reader r{path};
  const json& k = r.at(e, "cam_K", key + ".");
  if (!k.is_array() || k.size() != 9) throw InputError(path, key + ".cam_K", "must be a row-major 3x3 matrix of 9 numbers");
  double m[9];
  for (int i = 0; i < 9; ++i) m[i] = finiteNumber(k[i], path, key + ".cam_K");
  CameraFile f;
  CameraModel& c = f.camera;
  c.fx = m[0];
  c.cx = m[2];
  c.fy = m[4];
  c.cy = m[5];
  if (!(c.fx > 0) || !(c.fy > 0))
    throw InputError(path, key + ".cam_K", "fx and fy must be positive, got " + std::to_string(c.fx) + " and " + std::to_string(c.fy));
  if (e.contains("width") || e.contains("height")) {
    const double w = r.number(e, "width", key + "."), h = r.number(e, "height", key + ".");
    if (w < 1 || h < 1 || w > kMaxSide || h > kMaxSide || w != std::floor(w) || h != std::floor(h))
      throw InputError(path, key + ".width/height", "must be whole numbers in 1.." + std::to_string(kMaxSide));
    c.width = static_cast<int>(w);
    c.height = static_cast<int>(h);
    f.sized = true;
  }
  if (e.contains("depth_scale")) {
    f.depth_scale = r.number(e, "depth_scale", key + ".");
    if (!(f.depth_scale > 0)) throw InputError(path, key + ".depth_scale", "must be positive");
  }
  if (e.contains("cam_R_w2c") || e.contains("cam_t_w2c")) {
    const json& rj = r.at(e, "cam_R_w2c", key + ".");
    const json& tj = r.at(e, "cam_t_w2c", key + ".");
    if (!rj.is_array() || rj.size() != 9) throw InputError(path, key + ".cam_R_w2c", "must be 9 numbers");
    if (!tj.is_array() || tj.size() != 3) throw InputError(path, key + ".cam_t_w2c", "must be 3 numbers (mm)");
    Eigen::Isometry3d camera_T_world = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 9; ++i) camera_T_world.linear()(i / 3, i % 3) = finiteNumber(rj[i], path, key + ".cam_R_w2c");
    for (int i = 0; i < 3; ++i) camera_T_world.translation()[i] = finiteNumber(tj[i], path, key + ".cam_t_w2c") / 1000;
    const Eigen::Matrix3d rr = camera_T_world.linear();
    if ((rr.transpose() * rr - Eigen::Matrix3d::Identity()).norm() > 1e-3 || rr.determinant() < 0)
      throw InputError(path, key + ".cam_R_w2c", "is not a rotation");
    c.pose = camera_T_world.inverse();
    f.pose = true;
  }
  return f;
}

CameraFile readCameraFile(const std::string& path, int image) {
  if (!fs::is_regular_file(path)) throw InputError(path, "", fs::exists(path) ? "is not a file" : "does not exist");
  const std::string ext = fs::path(path).extension().string();
  return ext == ".json" ? readSceneCamera(path, image) : readCameraYaml(path);
}

// The depth range seen, so that no recorded return falls outside the camera's near and far.
void coverDepths(CameraModel& c, const Image<float>& cloud) {
  double lo = INFINITY, hi = 0;
  for (std::size_t i = 0; i < cloud.pixels(); ++i) {
    const float z = cloud.data[3 * i + 2];
    if (std::isfinite(z)) {
      lo = std::min<double>(lo, z);
      hi = std::max<double>(hi, z);
    }
  }
  if (hi <= 0) return;
  c.near = std::min(c.near, std::max(0.01, 0.9 * lo));
  c.far = std::max(c.far, 1.05 * hi);
}

std::size_t finitePoints(const Image<float>& cloud) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < cloud.pixels(); ++i) n += std::isfinite(cloud.data[3 * i + 2]);
  return n;
}

// A BOP image's files: depth/ID.png, rgb/ID.png or .jpg, the scene's scene_camera.json.
void locateBop(RecordedInput& in) {
  if (in.scene < 0) throw InputError("--scene", "", "--bop needs the scene id");
  if (in.image < 0) throw InputError("--image", "", "--bop needs the image id");
  if (!fs::is_directory(in.bop)) throw InputError(in.bop, "", fs::exists(in.bop) ? "is not a folder" : "does not exist");
  const fs::path scene = fs::path(in.bop) / padded6(in.scene);
  if (!fs::is_directory(scene)) {
    std::string splits;
    for (const char* s : {"train", "val", "test", "train_pbr", "test_primesense"})
      if (fs::is_directory(fs::path(in.bop) / s / padded6(in.scene))) splits += (splits.empty() ? "" : ", ") + std::string(s);
    throw InputError(in.bop, "scene", "no scene folder " + padded6(in.scene) +
                                          (splits.empty() ? std::string() : " (it is in the split folder " + splits + ")"));
  }
  const std::string id = padded6(in.image);
  const fs::path depth = scene / "depth" / (id + ".png");
  if (!fs::is_regular_file(depth)) throw InputError(scene.string(), "depth", "no depth image " + id + ".png: no image " + std::to_string(in.image) + " in scene " + std::to_string(in.scene));
  in.depth = depth.string();
  for (const char* ext : {".png", ".jpg"}) {
    const fs::path rgb = scene / "rgb" / (id + ext);
    if (in.rgb.empty() && fs::is_regular_file(rgb)) in.rgb = rgb.string();
  }
  in.camera = (scene / "scene_camera.json").string();
}

}  // namespace

RecordedFrame readRecordedFrame(const RecordedInput& given) {
  RecordedInput in = given;
  const int sources = !in.cloud.empty() + !in.depth.empty() + !in.bop.empty();
  if (sources != 1) throw InputError("perceive", "", "give one of --cloud, --depth or --bop");
  if (!in.bop.empty()) locateBop(in);
  if (in.cloud_frame != "camera" && in.cloud_frame != "world")
    throw InputError("--cloud-frame", "", "\"" + in.cloud_frame + "\" is not camera or world");
  if (in.depth_scale < 0 || !std::isfinite(in.depth_scale)) throw InputError("--depth-scale", "", "must be positive");
  RecordedFrame f;
  std::optional<CameraFile> cam;
  if (!in.camera.empty()) cam = readCameraFile(in.camera, in.image);

  if (!in.depth.empty()) {
    f.source = in.depth;
    const Image<std::uint16_t> depth = readPng16(in.depth);
    if (!cam) throw InputError(in.depth, "", "a depth image needs --camera (its intrinsics)");
    if (!cam->sized) {
      cam->camera.width = depth.width;
      cam->camera.height = depth.height;
    }
    if (depth.width != cam->camera.width || depth.height != cam->camera.height)
      throw InputError(in.camera, "width/height", "camera is " + std::to_string(cam->camera.width) + "x" +
                                                      std::to_string(cam->camera.height) + ", the depth image " +
                                                      std::to_string(depth.width) + "x" + std::to_string(depth.height));
    const double mm_per_unit = in.depth_scale > 0 ? in.depth_scale : cam->depth_scale;
    f.cloud = cloudFromDepth(depth, mm_per_unit / 1000, cam->camera);
    if (!in.rgb.empty()) {
      f.rgb = readPng(in.rgb);
      if (f.rgb.channels != 3) throw InputError(in.rgb, "", "expected a colour image (3 channels)");
      if (!in.rgb_camera.empty()) {
        // Another camera: its colour carried onto the depth pixels through the two poses.
        CameraFile colour = readCameraFile(in.rgb_camera, in.image);
        if (!colour.sized) {
          colour.camera.width = f.rgb.width;
          colour.camera.height = f.rgb.height;
        }
        if (f.rgb.width != colour.camera.width || f.rgb.height != colour.camera.height)
          throw InputError(in.rgb_camera, "width/height", "camera is " + std::to_string(colour.camera.width) + "x" +
                                                              std::to_string(colour.camera.height) + ", the colour image " +
                                                              std::to_string(f.rgb.width) + "x" + std::to_string(f.rgb.height));
        if (!cam->pose || !colour.pose)
          throw InputError(cam->pose ? in.rgb_camera : in.camera, "pose",
                           "missing: registering colour to depth needs both cameras' poses in one frame");
        f.rgb = registerColour(f.cloud, cam->camera, f.rgb, colour.camera);
      } else if (f.rgb.width != depth.width || f.rgb.height != depth.height) {
        throw InputError(in.rgb, "width/height", "colour is " + std::to_string(f.rgb.width) + "x" + std::to_string(f.rgb.height) +
                                                     ", the depth " + std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                                                     ": give --rgb-camera (with its pose) to register it");
      }
    }
    char note[64];
    std::snprintf(note, sizeof note, "depth image, %g mm per unit", mm_per_unit);
    f.note = note;
  } else {
    f.source = in.cloud;
    if (!in.rgb.empty() || !in.rgb_camera.empty())
      throw InputError("--rgb", "", "goes with --depth; a cloud carries its own colours");
    RecordedCloud rec = readPcd(in.cloud);
    if (rec.finite_points == 0) throw InputError(in.cloud, "DATA", "the cloud has no finite point");
    if (rec.cloud.height >= 2) {
      if (cam && !cam->sized) {
        cam->camera.width = rec.cloud.width;
        cam->camera.height = rec.cloud.height;
      }
      if (cam && (cam->camera.width != rec.cloud.width || cam->camera.height != rec.cloud.height))
        throw InputError(in.camera, "width/height", "camera is " + std::to_string(cam->camera.width) + "x" +
                                                        std::to_string(cam->camera.height) + ", the cloud " +
                                                        std::to_string(rec.cloud.width) + "x" + std::to_string(rec.cloud.height));
      if (!cam) {
        CameraFile fitted;
        try {
          fitted.camera = fitIntrinsics(rec.cloud);
        } catch (const std::invalid_argument& e) {
          throw InputError(in.cloud, "DATA", e.what());
        }
        cam = fitted;
        f.note = "intrinsics fitted from the points";
      }
      f.cloud = std::move(rec.cloud);
      f.rgb = std::move(rec.rgb);
    } else {
      if (!cam)
        throw InputError(in.cloud, "HEIGHT",
                         "the cloud is unorganized (height 1): give --camera so that its points can be projected into an image");
      if (!cam->sized) throw InputError(in.camera, "width/height", "missing: the image to project the cloud into needs a size");
      Image<float> points = std::move(rec.cloud);
      if (in.cloud_frame == "world") {
        if (!cam->pose) throw InputError(in.camera, "pose", "missing: points in the world frame need the camera's world pose");
        const Eigen::Isometry3f camera_T_world = cam->camera.pose.inverse().cast<float>();
        for (std::size_t i = 0; i < points.pixels(); ++i) {
          Eigen::Map<Eigen::Vector3f> p(&points.data[3 * i]);
          if (p.allFinite()) p = camera_T_world * Eigen::Vector3f(p);
        }
      }
      ProjectedCloud projected = projectCloud(points, rec.rgb, cam->camera);
      if (projected.kept == 0) throw InputError(in.cloud, "DATA", "no point falls into the camera's image");
      f.note = "projected: " + std::to_string(projected.kept) + " points kept, " + std::to_string(projected.hidden) +
               " behind nearer ones, " + std::to_string(projected.outside) + " outside the image";
      f.cloud = std::move(projected.cloud);
      f.rgb = std::move(projected.rgb);
    }
  }
  if (finitePoints(f.cloud) == 0) throw InputError(f.source, "", "no valid depth in the frame");
  f.camera = cam->camera;
  f.pose_given = cam->pose;
  coverDepths(f.camera, f.cloud);
  if (!f.pose_given) {
    // No pose: "up" from the plane the pile stands on.
    const SupportPlane plane = estimateSupportPlane(f.cloud);
    if (plane.found) {
      f.camera.pose = plane.world_T_camera;
      f.support = plane;
    } else {
      f.camera.pose = defaultCamera(Bin{}).pose;  // no plane either: looking straight down
    }
  }
  return f;
}

}  // namespace pilepick
