#pragma once
/// \file
/// \brief A scene: the bin on its table, the camera, and the objects placed in the bin.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "pilepick/core/camera.h"
#include "pilepick/core/mesh.h"

namespace pilepick {

class Catalog;

/// \brief An open box standing on a table. Its frame has z up, the origin at the
/// centre of the inner floor.
struct Bin {
  Eigen::Vector2d inner_size{0.40, 0.30};
  double wall_height = 0.15;
  double wall_thickness = 0.01;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< world_T_bin
  Eigen::Vector2d table_size{1.2, 1.0};                    ///< 0 x 0: no table
};

/// \brief One object of the scene, an instance of a catalog class.
struct SceneObject {
  std::string class_name;
  int class_id = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< world_T_object
  double scale = 1.0;
  std::optional<Eigen::Vector3f> colour;  ///< overrides the class's base colour
};

/// \brief Everything needed to render one view of a pile.
struct Scene {
  unsigned seed = 0;
  Bin bin;
  CameraModel camera;
  std::vector<SceneObject> objects;
};

/// \brief The reference camera for a bin: 0.60 m above the centre of its floor, looking
/// straight down, image top towards the bin's +y.
CameraModel defaultCamera(const Bin& bin);

class Rng;

/// \brief A direction to tilt a camera in, radians from straight down and about the bin's z.
struct CameraTilt {
  double tilt_rad = 0;
  double azimuth_rad = 0;
};

/// \brief A tilt of at most `max_tilt_deg` towards a random side, spread evenly over the
/// disc of tilt and azimuth (nearly the cone's solid angle for small tilts). Draws the
/// tilt, then the azimuth.
CameraTilt randomTilt(double max_tilt_deg, Rng& rng);

/// \brief `nominal` moved to `distance` from `target` (bin frame), tilted from straight down
/// by `tilt` and aimed at `target`, image top turned towards `up` (bin frame, not parallel
/// to the view): how real cameras stand over a bin.
CameraModel tiltedCamera(const CameraModel& nominal, const Bin& bin, double distance, const CameraTilt& tilt,
                         const Eigen::Vector3d& target = Eigen::Vector3d::Zero(),
                         const Eigen::Vector3d& up = Eigen::Vector3d::UnitY());

/// \brief Reads and validates a scene YAML file against `catalog`. Throws InputError
/// ("file: field: problem") on unknown keys, unknown classes, rotations that cannot be
/// normalised, objects outside the bin, bad intrinsics and missing files.
Scene loadScene(const std::string& path, const Catalog& catalog);

/// \brief loadScene on a scene file's text held in memory, named `origin` in errors.
Scene parseScene(const std::string& text, const std::string& origin, const Catalog& catalog);

/// \brief Reads a camera file: a scene's `camera` section on its own (width, height, fx,
/// fy, cx, cy, near, far, pose, noise). Without a pose the camera is the reference one,
/// 0.60 m above the world origin looking straight down. Throws InputError.
CameraModel loadCamera(const std::string& path);

/// \brief A camera file that loadCamera reads back to the same values.
std::string encodeCamera(const CameraModel& camera);

/// \brief The scene as YAML that loadScene reads back to the same values.
std::string encodeScene(const Scene& scene);

/// \brief Which part of the bin a mesh holds.
enum class BinPart { Floor, Walls, All };

/// \brief The bin's floor, its four walls, or both (world frame).
TriangleMesh binMesh(const Bin& bin, BinPart part = BinPart::All);

/// \brief The table top under the bin (world frame); empty when the table has no size.
TriangleMesh tableMesh(const Bin& bin);

/// \brief True when the mesh (world frame) lies inside the bin's inner walls and above
/// its floor, within `tolerance` metres.
bool insideBin(const TriangleMesh& world_mesh, const Bin& bin, double tolerance = 0.002);

/// \brief World mesh of an object: its class mesh scaled and posed.
TriangleMesh objectMesh(const SceneObject& object, const Catalog& catalog);

}  // namespace pilepick
