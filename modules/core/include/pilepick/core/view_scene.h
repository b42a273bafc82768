#pragma once
/// \file
/// \brief What a view of a pile shows, in the world frame: layers of axis-aligned blocks
/// (voxels, pruned octree leaves, cloud points), oriented boxes (the gripper, a held object)
/// and tubes (a path, a box's edges). The picture renderer and the 3D page draw the same.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "pilepick/core/oriented_box.h"

namespace pilepick {

using Rgb = std::array<std::uint8_t, 3>;

/// \brief An axis-aligned box: a voxel, a merged octree leaf or a point's splat.
struct ViewBlock {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  Eigen::Vector3f size = Eigen::Vector3f::Zero();  ///< edge lengths (m)
  Rgb colour{128, 128, 128};
  std::int32_t label = -1;  ///< index into ViewScene::labels; -1: none
};

/// \brief A solid oriented box.
struct ViewBox {
  OrientedBox box;
  Rgb colour{128, 128, 128};
  std::int32_t label = -1;
};

/// \brief A round tube along a polyline.
struct ViewTube {
  std::vector<Eigen::Vector3f> points;
  float radius = 0.002f;
  Rgb colour{0, 0, 0};
};

/// \brief Things shown or hidden together.
struct ViewLayer {
  std::string name;      ///< "occupied", "unknown", "cloud", "segments", "path"
  float opacity = 1.f;   ///< below 1: drawn faint, what lies behind shows through
  bool visible = true;   ///< false: off unless switched on
  std::vector<ViewBlock> blocks;
  std::vector<ViewBox> boxes;
  std::vector<ViewTube> tubes;
};

/// \brief A colour and what it means.
struct LegendEntry {
  Rgb colour{0, 0, 0};
  std::string text;
};

/// \brief Everything a view shows and says.
struct ViewScene {
  std::string title;
  std::vector<ViewLayer> layers;
  std::vector<std::string> labels;   ///< label index -> text ("segment 3: bowl")
  std::vector<LegendEntry> legend;
  std::vector<std::string> notes;    ///< resolution, voxel counts, bounds

  /// \brief The box around everything of the visible layers (empty when nothing is).
  Eigen::AlignedBox3f bounds() const {
    Eigen::AlignedBox3f b;
    for (const ViewLayer& layer : layers) {
      if (!layer.visible) continue;
      for (const ViewBlock& k : layer.blocks) {
        b.extend(k.centre - 0.5f * k.size);
        b.extend(k.centre + 0.5f * k.size);
      }
      for (const ViewBox& x : layer.boxes) {
        const Eigen::Vector3f half = x.box.alignedHalfExtent().cast<float>();
        b.extend(x.box.center.cast<float>() - half);
        b.extend(x.box.center.cast<float>() + half);
      }
      for (const ViewTube& t : layer.tubes)
        for (const Eigen::Vector3f& p : t.points) {
          b.extend(p - Eigen::Vector3f::Constant(t.radius));
          b.extend(p + Eigen::Vector3f::Constant(t.radius));
        }
    }
    return b;
  }
};

}  // namespace pilepick
