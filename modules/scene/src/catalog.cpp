#include "pilepick/scene/catalog.h"

#include <filesystem>
#include <set>

#include "pilepick/config/yaml_field.h"
#include "pilepick/scene/mesh_io.h"
#include "pilepick/scene/shapes.h"

namespace pilepick {
namespace {

constexpr int kSegments = 48;

double positive(const yaml::Field& f, const std::string& key) {
  const double v = f.require(key).asDouble();
  if (v <= 0) f[key].fail("must be positive");
  return v;
}

// Procedural shapes: each type's parameters, sized in metres.
TriangleMesh makeShape(const yaml::Field& f, bool& concave, std::vector<shapes::ConvexPart>& parts) {
  const std::string type = f.require("type").asString();
  concave = false;
  try {
    if (type == "box") {
      f.requireMapWith({"type", "size"});
      const auto s = f.require("size").asDoubles<3>();
      for (double v : s)
        if (v <= 0) f["size"].fail("must be positive");
      return shapes::box(s[0], s[1], s[2]);
    }
    if (type == "cylinder") {
      f.requireMapWith({"type", "radius", "height"});
      return shapes::cylinder(positive(f, "radius"), positive(f, "height"), kSegments);
    }
    if (type == "vessel") {
      f.requireMapWith({"type", "bottom_radius", "top_radius", "height", "wall", "rounding"});
      concave = true;
      return shapes::vessel(positive(f, "bottom_radius"), positive(f, "top_radius"), positive(f, "height"),
                            positive(f, "wall"), f.getDouble("rounding", 0), kSegments, &parts);
    }
    if (type == "mug") {
      f.requireMapWith({"type", "radius", "height", "wall", "handle_arc", "handle_tube"});
      concave = true;
      const double r = positive(f, "radius"), h = positive(f, "height"), w = positive(f, "wall");
      TriangleMesh m = shapes::vessel(r, r, h, w, 0, kSegments, &parts);
      std::vector<shapes::ConvexPart> handle_parts;
      TriangleMesh handle = shapes::handle(positive(f, "handle_arc"), positive(f, "handle_tube"), kSegments, &handle_parts);
      // The handle's ends sit inside the wall, so the union stays one solid.
      const Eigen::Vector3f at(static_cast<float>(r - w / 2), 0, 0);
      m.append(transformed(handle, Eigen::Isometry3d(Eigen::Translation3d(at.cast<double>()))));
      shapes::translate(handle_parts, at);
      parts.insert(parts.end(), handle_parts.begin(), handle_parts.end());
      shapes::centre(m, &parts);
      return m;
    }
    if (type == "bottle" || type == "spray_bottle") {
      if (type == "bottle")
        f.requireMapWith({"type", "radius", "height", "neck_radius", "neck_height", "flatten"});
      else
        f.requireMapWith({"type", "radius", "height", "neck_radius", "neck_height", "flatten", "head"});
      const double r = positive(f, "radius"), h = positive(f, "height");
      TriangleMesh m = shapes::bottle(r, h, positive(f, "neck_radius"), positive(f, "neck_height"),
                                      f.getDouble("flatten", 1.0), kSegments);
      if (type == "spray_bottle") {
        // The trigger head: a box on the neck reaching forward over the body.
        const auto s = f.require("head").asDoubles<3>();
        const Eigen::AlignedBox3f b = bounds(m);
        TriangleMesh head = shapes::box(s[0], s[1], s[2]);
        m.append(transformed(head, Eigen::Isometry3d(Eigen::Translation3d(s[0] / 2 - r * 0.3, 0, b.max().z() + s[2] / 2 - 0.005))));
        shapes::centre(m);
      }
      return m;
    }
  } catch (const std::invalid_argument& e) {
    f.fail(e.what());
  }
  f["type"].fail("unknown shape type '" + type + "' (expected box, cylinder, vessel, mug, bottle, spray_bottle)");
}

Eigen::Vector3f readColour(const yaml::Field& f) {
  const auto c = f.asDoubles<3>();
  for (double v : c)
    if (v < 0 || v > 1) f.fail("colour components must lie in [0, 1]");
  return Eigen::Vector3f(c[0], c[1], c[2]);
}

LabelPattern readPattern(const yaml::Field& f) {
  const std::string p = f.asString();
  if (p == "solid") return LabelPattern::Solid;
  if (p == "band") return LabelPattern::Band;
  if (p == "stripes") return LabelPattern::Stripes;
  if (p == "sectors") return LabelPattern::Sectors;
  if (p == "checker") return LabelPattern::Checker;
  if (p == "dots") return LabelPattern::Dots;
  if (p == "split") return LabelPattern::Split;
  f.fail("unknown pattern '" + p + "' (expected solid, band, stripes, sectors, checker, dots, split)");
}

}  // namespace

Catalog Catalog::load(const std::string& path) {
  const yaml::Field root = yaml::Field::load(path);
  root.requireMapWith({"classes"});
  const yaml::Field list = root.require("classes");
  list.requireSequence();
  if (list.size() == 0) list.fail("no classes");
  Catalog catalog;
  std::set<int> ids;
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const yaml::Field c = list[i];
    c.requireMapWith({"name", "id", "shape", "mesh", "mesh_scale", "colour", "label"});
    ObjectClass oc;
    oc.name = c.require("name").asString();
    if (oc.name.empty() || !names.insert(oc.name).second) c["name"].fail("empty or repeated class name");
    oc.id = static_cast<int>(c.require("id").asInt());
    if (oc.id <= 0 || oc.id > 65535 || !ids.insert(oc.id).second) c["id"].fail("id must be unique and in 1..65535");
    if (c.has("shape") == c.has("mesh")) c.fail("needs exactly one of 'shape' and 'mesh'");
    if (c.has("shape")) {
      oc.shape = c["shape"].require("type").asString();
      oc.mesh = makeShape(c["shape"], oc.concave, oc.convex_parts);
    } else {
      std::filesystem::path file = c["mesh"].asString();
      if (file.is_relative()) file = std::filesystem::path(path).parent_path() / file;
      oc.shape = "mesh";
      oc.mesh = readMesh(file.string());
      const double scale = c.getDouble("mesh_scale", 1.0);
      if (scale <= 0) c["mesh_scale"].fail("must be positive");
      oc.mesh = transformed(oc.mesh, Eigen::Isometry3d::Identity(), scale);
      shapes::centre(oc.mesh);
    }
    if (c.has("colour")) oc.appearance.colour = readColour(c["colour"]);
    if (c.has("label")) {
      const yaml::Field l = c["label"];
      l.requireMapWith({"pattern", "colour", "from", "to", "count"});
      oc.appearance.pattern = readPattern(l.require("pattern"));
      if (l.has("colour")) oc.appearance.label_colour = readColour(l["colour"]);
      oc.appearance.from = static_cast<float>(l.getDouble("from", oc.appearance.from));
      oc.appearance.to = static_cast<float>(l.getDouble("to", oc.appearance.to));
      oc.appearance.count = static_cast<int>(l.getInt("count", oc.appearance.count));
      if (oc.appearance.count < 1 || oc.appearance.count > 1000) l["count"].fail("must be in 1..1000");
    }
    catalog.classes_.push_back(std::move(oc));
  }
  return catalog;
}

const ObjectClass* Catalog::find(const std::string& name) const {
  for (const auto& c : classes_)
    if (c.name == name) return &c;
  return nullptr;
}

const ObjectClass* Catalog::findId(int id) const {
  for (const auto& c : classes_)
    if (c.id == id) return &c;
  return nullptr;
}

std::vector<std::string> Catalog::classNames() const {
  std::vector<std::string> out;
  for (const auto& c : classes_) out.push_back(c.name);
  return out;
}

std::string Catalog::names() const {
  std::string s;
  for (const auto& c : classes_) s += (s.empty() ? "" : ", ") + c.name;
  return s;
}

std::map<int, Eigen::Vector3d> Catalog::sizes() const {
  std::map<int, Eigen::Vector3d> out;
  for (const auto& c : classes_)
    if (!c.mesh.vertices.empty()) out[c.id] = bounds(c.mesh).sizes().cast<double>();
  return out;
}

}  // namespace pilepick
