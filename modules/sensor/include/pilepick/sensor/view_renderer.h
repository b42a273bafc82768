#pragma once
/// \file
/// \brief Pictures of a ViewScene without a display or a GPU: Embree ray casting of its
/// blocks (user primitives, a slab test each), boxes (quads) and tubes (round curves),
/// Lambert shading, cell outlines, and faint layers as a haze that deepens with every one of
/// their surfaces a ray crosses.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "pilepick/core/camera.h"
#include "pilepick/core/image.h"
#include "pilepick/core/view_scene.h"

namespace pilepick {

/// \brief How a picture is made.
struct ViewRenderOptions {
  Rgb background{255, 255, 255};
  bool outlines = true;  ///< darken the edges of blocks and boxes, where they span >= 3 px
  int threads = 0;       ///< 0: all cores; the picture does not depend on it
};

/// \brief The visible layers of one scene, ready to be seen from any camera.
class ViewRenderer {
public:
  /// \brief Builds the ray-casting structures. Blocks whose six neighbours in their layer
  /// are blocks of their size are left out (nothing can see them); so are the faces two
  /// equal blocks of a faint layer share.
  explicit ViewRenderer(const ViewScene& scene);
  ~ViewRenderer();
  ViewRenderer(const ViewRenderer&) = delete;
  ViewRenderer& operator=(const ViewRenderer&) = delete;

  /// \brief RGB image (3 channels) of the scene seen by `camera` (its noise is ignored).
  Image<std::uint8_t> render(const CameraModel& camera, const ViewRenderOptions& options = {}) const;

  /// \brief Reference for benchmarks: one bare first-hit Embree pass over the same
  /// primitives and rays, storing only the distance.
  void castBare(const CameraModel& camera, std::vector<float>& t, int threads = 0) const;

  /// \brief Blocks, quads and curve segments handed to Embree.
  std::size_t primitives() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// \brief Pinhole cameras of `width` x `height` framing `bounds` from the named sides:
/// "top" (looking down, +y up the image), "front" (looking along +y), "side" (looking
/// along -x), "iso" (from -x -y +z). Throws std::invalid_argument on another name, an empty
/// box or a size below 16 px.
std::vector<CameraModel> standardViews(const Eigen::AlignedBox3f& bounds, const std::vector<std::string>& names,
                                       int width, int height);

}  // namespace pilepick
