#include "pilepick/scene/scene.h"

#include <cmath>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "pilepick/config/yaml_field.h"
#include "pilepick/core/error.h"
#include "pilepick/core/random.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/shapes.h"

namespace pilepick {
namespace {

constexpr int kMaxImageSide = 8192;
constexpr double kInsideTolerance = 0.002;  // metres an object may touch past a wall

double positive(const yaml::Field& f, const std::string& key, double fallback) {
  const double v = f.getDouble(key, fallback);
  if (v <= 0) f[key].fail("must be positive, got " + std::to_string(v));
  return v;
}

Bin readBin(const yaml::Field& f) {
  Bin bin;
  f.requireMapWith({"inner_size", "wall_height", "wall_thickness", "pose", "table_size"});
  if (f.has("inner_size")) {
    const auto s = f["inner_size"].asDoubles<2>();
    if (s[0] <= 0 || s[1] <= 0) f["inner_size"].fail("must be positive");
    bin.inner_size = {s[0], s[1]};
  }
  bin.wall_height = positive(f, "wall_height", bin.wall_height);
  bin.wall_thickness = positive(f, "wall_thickness", bin.wall_thickness);
  if (f.has("pose")) bin.pose = yaml::readPose(f["pose"], false);
  if (f.has("table_size")) {
    const auto s = f["table_size"].asDoubles<2>();
    if (s[0] < 0 || s[1] < 0) f["table_size"].fail("must not be negative");
    bin.table_size = {s[0], s[1]};
  }
  return bin;
}

DepthNoise readNoise(const yaml::Field& f) {
  f.requireMapWith({"enabled", "axial_a", "axial_b", "axial_z0", "lateral_px", "edge_threshold", "edge_dropout", "seed"});
  DepthNoise n;
  n.enabled = f.getBool("enabled", true);
  n.axial_a = f.getDouble("axial_a", n.axial_a);
  n.axial_b = f.getDouble("axial_b", n.axial_b);
  n.axial_z0 = f.getDouble("axial_z0", n.axial_z0);
  n.lateral_px = f.getDouble("lateral_px", n.lateral_px);
  n.edge_threshold = f.getDouble("edge_threshold", n.edge_threshold);
  n.edge_dropout = f.getDouble("edge_dropout", n.edge_dropout);
  if (n.axial_a < 0 || n.axial_b < 0 || n.lateral_px < 0) f.fail("noise parameters must not be negative");
  if (n.edge_dropout < 0 || n.edge_dropout > 1) f["edge_dropout"].fail("must lie in [0, 1]");
  const long seed = f.getInt("seed", 0);
  if (seed < 0) f["seed"].fail("must not be negative");
  n.seed = static_cast<unsigned>(seed);
  return n;
}

CameraModel readCamera(const yaml::Field& f, const Bin& bin) {
  CameraModel c = defaultCamera(bin);
  f.requireMapWith({"width", "height", "fx", "fy", "cx", "cy", "near", "far", "pose", "noise"});
  for (const char* key : {"width", "height"}) {
    const long v = f.getInt(key, key[0] == 'w' ? c.width : c.height);
    if (v <= 0 || v > kMaxImageSide)
      f[key].fail("image size must be in 1.." + std::to_string(kMaxImageSide) + ", got " + std::to_string(v));
    (key[0] == 'w' ? c.width : c.height) = static_cast<int>(v);
  }
  c.fx = positive(f, "fx", c.fx);
  c.fy = positive(f, "fy", c.fy);
  c.cx = f.getDouble("cx", c.width / 2.0);
  c.cy = f.getDouble("cy", c.height / 2.0);
  c.near = positive(f, "near", c.near);
  c.far = positive(f, "far", c.far);
  if (c.far <= c.near) f["far"].fail("must be greater than near");
  if (f.has("pose")) c.pose = yaml::readPose(f["pose"], true);
  if (f.has("noise")) c.noise = readNoise(f["noise"]);
  return c;
}

void checkInsideBin(const yaml::Field& f, const TriangleMesh& world_mesh, const Bin& bin) {
  if (!insideBin(world_mesh, bin, kInsideTolerance)) {
    const Eigen::AlignedBox3f b = bounds(transformed(world_mesh, bin.pose.inverse()));
    std::ostringstream s;
    s.precision(3);
    s << "object outside the bin (extends over x " << b.min().x() << ".." << b.max().x() << ", y " << b.min().y()
      << ".." << b.max().y() << ", z from " << b.min().z() << "; inner half-size " << bin.inner_size.x() / 2 << " x "
      << bin.inner_size.y() / 2 << ")";
    f.fail(s.str());
  }
}

void emitPose(YAML::Emitter& out, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector3d t = pose.translation();
  out << YAML::Key << "pose" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "position" << YAML::Value << YAML::Flow << YAML::BeginSeq << t.x() << t.y() << t.z()
      << YAML::EndSeq;
  out << YAML::Key << "quaternion" << YAML::Value << YAML::Flow << YAML::BeginSeq << q.w() << q.x() << q.y() << q.z()
      << YAML::EndSeq;
  out << YAML::EndMap;
}

void emitCamera(YAML::Emitter& out, const CameraModel& c) {
  out << YAML::BeginMap;
  out << YAML::Key << "width" << YAML::Value << c.width << YAML::Key << "height" << YAML::Value << c.height;
  out << YAML::Key << "fx" << YAML::Value << c.fx << YAML::Key << "fy" << YAML::Value << c.fy;
  out << YAML::Key << "cx" << YAML::Value << c.cx << YAML::Key << "cy" << YAML::Value << c.cy;
  out << YAML::Key << "near" << YAML::Value << c.near << YAML::Key << "far" << YAML::Value << c.far;
  emitPose(out, c.pose);
  if (c.noise.enabled) {
    const DepthNoise& n = c.noise;
    out << YAML::Key << "noise" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "enabled" << YAML::Value << true;
    out << YAML::Key << "axial_a" << YAML::Value << n.axial_a << YAML::Key << "axial_b" << YAML::Value << n.axial_b;
    out << YAML::Key << "axial_z0" << YAML::Value << n.axial_z0 << YAML::Key << "lateral_px" << YAML::Value
        << n.lateral_px;
    out << YAML::Key << "edge_threshold" << YAML::Value << n.edge_threshold << YAML::Key << "edge_dropout"
        << YAML::Value << n.edge_dropout << YAML::Key << "seed" << YAML::Value << n.seed;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

}  // namespace

CameraModel defaultCamera(const Bin& bin) {
  CameraModel c;
  c.pose = bin.pose * lookAt({0, 0, 0.6}, {0, 0, 0});
  return c;
}

CameraTilt randomTilt(double max_tilt_deg, Rng& rng) {
  CameraTilt t;
  t.tilt_rad = max_tilt_deg * M_PI / 180 * std::sqrt(rng.uniform());
  t.azimuth_rad = rng.uniform(0, 2 * M_PI);
  return t;
}

CameraModel tiltedCamera(const CameraModel& nominal, const Bin& bin, double distance, const CameraTilt& tilt,
                         const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  CameraModel c = nominal;
  const double t = tilt.tilt_rad, a = tilt.azimuth_rad;
  const Eigen::Vector3d eye = target + distance * Eigen::Vector3d(std::sin(t) * std::cos(a), std::sin(t) * std::sin(a), std::cos(t));
  c.pose = bin.pose * lookAt(eye, target, up);
  return c;
}

std::string encodeCamera(const CameraModel& camera) {
  YAML::Emitter out;
  out.SetDoublePrecision(9);
  emitCamera(out, camera);
  return std::string(out.c_str()) + "\n";
}

CameraModel loadCamera(const std::string& path) {
  return readCamera(yaml::Field::load(path), Bin{});
}

namespace {

Scene readScene(const yaml::Field& root, const Catalog& catalog) {
  root.requireMapWith({"seed", "bin", "camera", "objects"});
  Scene scene;
  const long seed = root.getInt("seed", 0);
  if (seed < 0) root["seed"].fail("must not be negative");
  scene.seed = static_cast<unsigned>(seed);
  if (root.has("bin")) scene.bin = readBin(root["bin"]);
  scene.camera = readCamera(root.has("camera") ? root["camera"] : yaml::Field(YAML::Node(YAML::NodeType::Map), root.file(), "camera"), scene.bin);
  const yaml::Field objects = root.require("objects");
  objects.requireSequence();
  if (objects.size() > 65535) objects.fail("more than 65535 objects");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const yaml::Field o = objects[i];
    o.requireMapWith({"class", "pose", "scale", "colour"});
    SceneObject obj;
    obj.class_name = o.require("class").asString();
    const ObjectClass* cls = catalog.find(obj.class_name);
    if (!cls) o["class"].fail("unknown class '" + obj.class_name + "' (known: " + catalog.names() + ")");
    obj.class_id = cls->id;
    obj.pose = yaml::readPose(o.require("pose"), false);
    obj.scale = positive(o, "scale", 1.0);
    if (obj.scale > 10) o["scale"].fail("must be at most 10");
    if (o.has("colour")) {
      const auto c = o["colour"].asDoubles<3>();
      for (double v : c)
        if (v < 0 || v > 1) o["colour"].fail("colour components must lie in [0, 1]");
      obj.colour = Eigen::Vector3f(c[0], c[1], c[2]);
    }
    checkInsideBin(o, objectMesh(obj, catalog), scene.bin);
    scene.objects.push_back(std::move(obj));
  }
  return scene;
}

}  // namespace

Scene loadScene(const std::string& path, const Catalog& catalog) {
  return readScene(yaml::Field::load(path), catalog);
}

Scene parseScene(const std::string& text, const std::string& origin, const Catalog& catalog) {
  return readScene(yaml::Field::parse(text, origin), catalog);
}

std::string encodeScene(const Scene& scene) {
  YAML::Emitter out;
  out.SetDoublePrecision(9);
  out << YAML::BeginMap << YAML::Key << "seed" << YAML::Value << scene.seed;
  const Bin& b = scene.bin;
  out << YAML::Key << "bin" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "inner_size" << YAML::Value << YAML::Flow << YAML::BeginSeq << b.inner_size.x()
      << b.inner_size.y() << YAML::EndSeq;
  out << YAML::Key << "wall_height" << YAML::Value << b.wall_height;
  out << YAML::Key << "wall_thickness" << YAML::Value << b.wall_thickness;
  out << YAML::Key << "table_size" << YAML::Value << YAML::Flow << YAML::BeginSeq << b.table_size.x()
      << b.table_size.y() << YAML::EndSeq;
  emitPose(out, b.pose);
  out << YAML::EndMap;
  out << YAML::Key << "camera" << YAML::Value;
  emitCamera(out, scene.camera);
  out << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  for (const auto& o : scene.objects) {
    out << YAML::BeginMap << YAML::Key << "class" << YAML::Value << o.class_name;
    emitPose(out, o.pose);
    if (o.scale != 1.0) out << YAML::Key << "scale" << YAML::Value << o.scale;
    if (o.colour)
      out << YAML::Key << "colour" << YAML::Value << YAML::Flow << YAML::BeginSeq << (*o.colour)[0] << (*o.colour)[1]
          << (*o.colour)[2] << YAML::EndSeq;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

TriangleMesh binMesh(const Bin& bin, BinPart part) {
  const double ix = bin.inner_size.x(), iy = bin.inner_size.y(), t = bin.wall_thickness, h = bin.wall_height;
  TriangleMesh m;
  auto add = [&](double sx, double sy, double sz, double x, double y, double z) {
    m.append(transformed(shapes::box(sx, sy, sz), Eigen::Isometry3d(Eigen::Translation3d(x, y, z))));
  };
  if (part != BinPart::Walls) add(ix + 2 * t, iy + 2 * t, t, 0, 0, -t / 2);  // floor, its top at z = 0
  if (part != BinPart::Floor) {
    add(t, iy + 2 * t, h, -(ix + t) / 2, 0, h / 2);
    add(t, iy + 2 * t, h, (ix + t) / 2, 0, h / 2);
    add(ix, t, h, 0, -(iy + t) / 2, h / 2);
    add(ix, t, h, 0, (iy + t) / 2, h / 2);
  }
  return transformed(m, bin.pose);
}

TriangleMesh tableMesh(const Bin& bin) {
  if (bin.table_size.x() <= 0 || bin.table_size.y() <= 0) return {};
  const double thick = 0.02;
  const TriangleMesh top = shapes::box(bin.table_size.x(), bin.table_size.y(), thick);
  return transformed(top, bin.pose * Eigen::Translation3d(0, 0, -bin.wall_thickness - thick / 2));
}

bool insideBin(const TriangleMesh& world_mesh, const Bin& bin, double tolerance) {
  const Eigen::AlignedBox3f b = bounds(transformed(world_mesh, bin.pose.inverse()));
  const Eigen::Vector2f half = (bin.inner_size / 2 + Eigen::Vector2d::Constant(tolerance)).cast<float>();
  return b.min().x() >= -half.x() && b.max().x() <= half.x() && b.min().y() >= -half.y() && b.max().y() <= half.y() &&
         b.min().z() >= -tolerance;
}

TriangleMesh objectMesh(const SceneObject& object, const Catalog& catalog) {
  const ObjectClass* cls = catalog.find(object.class_name);
  if (!cls) throw std::invalid_argument("objectMesh: unknown class " + object.class_name);
  return transformed(cls->mesh, object.pose, object.scale);
}

}  // namespace pilepick
