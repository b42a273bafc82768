#pragma once
/// \file
/// \brief The object catalog: every class pilepick knows, its shape and its look.
#include <map>
#include <string>
#include <vector>

#include "pilepick/core/mesh.h"
#include "pilepick/scene/appearance.h"

namespace pilepick {

/// \brief One object class: a stable id, a closed mesh in metres centred on its
/// bounding box, and an appearance.
struct ObjectClass {
  int id = 0;
  std::string name;
  std::string shape;     ///< procedural shape type, or "mesh" for a user mesh file
  bool concave = false;  ///< has cavities (bowl, mug, cup): physics needs a decomposition
  TriangleMesh mesh;
  /// \brief For concave classes: point sets whose convex hulls together approximate the
  /// solid (physics collides with these); empty for convex classes.
  std::vector<std::vector<Eigen::Vector3f>> convex_parts;
  Appearance appearance;
};

/// \brief The classes of `configs/catalog.yaml` (or a user's file), with procedural
/// shapes generated and user meshes loaded at load time.
class Catalog {
public:
  /// \brief Reads and validates a catalog file. Throws InputError on any problem.
  static Catalog load(const std::string& path);

  /// \brief The class of this name, or nullptr.
  const ObjectClass* find(const std::string& name) const;
  /// \brief The class of this id, or nullptr.
  const ObjectClass* findId(int id) const;
  const std::vector<ObjectClass>& classes() const { return classes_; }
  /// \brief Every class name, in catalog order.
  std::vector<std::string> classNames() const;
  /// \brief Comma-separated class names, for messages.
  std::string names() const;
  /// \brief Per class id, the size of its mesh's bounding box (metres, in the mesh's own
  /// axes); classes without a mesh are left out.
  std::map<int, Eigen::Vector3d> sizes() const;

private:
  std::vector<ObjectClass> classes_;
};

}  // namespace pilepick
