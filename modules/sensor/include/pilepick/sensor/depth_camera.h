#pragma once
/// \file
/// \brief The synthetic depth camera: Embree ray casting of a scene into depth, an
/// organized cloud, RGB, the visible-instance map and every object's full mask.
///
/// Full (amodal) masks come from the same traversal as depth: an intersection filter
/// records every object a camera ray passes through and rejects the hit, so Embree
/// walks all surfaces along the ray; the nearest recorded hit gives depth and the
/// visible object. No object is rendered alone.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pilepick/core/camera.h"
#include "pilepick/core/frame.h"
#include "pilepick/core/mesh.h"
#include "pilepick/scene/appearance.h"

namespace pilepick {

class Catalog;
struct Scene;

/// \brief One surface the camera can see.
struct Body {
  TriangleMesh mesh;  ///< in the world frame
  Appearance appearance;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< world_T_local, for the label pattern
  Eigen::AlignedBox3f local_box;                           ///< bounds of the mesh in its local frame
  std::uint16_t instance = 0;                              ///< object index + 1; 0 for bin and table
  bool backdrop = false;  ///< nothing of interest lies behind it (bin floor, table): rays end there
  std::string class_name;
  int class_id = 0;
};

/// \brief A directional light plus ambient light (Lambert shading).
struct Lighting {
  Eigen::Vector3f direction{0.25f, -0.35f, 1.f};  ///< towards the light, world frame
  float ambient = 0.35f;
  float diffuse = 0.65f;
};

/// \brief What one render computes. Depth and the cloud are always computed.
struct RenderOptions {
  Lighting lighting;
  bool masks = true;  ///< visible map and full masks (all-hits traversal)
  bool rgb = true;    ///< shaded colour image
  int threads = 0;    ///< 0: all cores
};

/// \brief A depth camera looking at a fixed set of bodies (one Embree scene).
class DepthCamera {
public:
  /// \brief Builds the ray-casting structure. Instances must be 1..N, each used once.
  /// `embree_config` goes to rtcNewDevice, e.g. "max_isa=sse4.2" to cast with narrower
  /// SIMD than the CPU has: the same visible map and masks, depth within its last bits.
  DepthCamera(const CameraModel& camera, std::vector<Body> bodies, const std::string& embree_config = {});
  ~DepthCamera();
  DepthCamera(const DepthCamera&) = delete;
  DepthCamera& operator=(const DepthCamera&) = delete;

  /// \brief Renders one frame; the camera's noise model applies to depth and cloud.
  Frame render(const RenderOptions& options = {}) const;

  /// \brief Renders into `frame`, reusing its storage: the way to render many views.
  void render(const RenderOptions& options, Frame& frame) const;

  /// \brief Reference for benchmarks: a bare first-hit loop over the same rays on
  /// `threads` threads, storing only the hit distance; one rtcIntersect1 per ray, or
  /// rtcIntersect16 over packets of 16 pixels as render() casts them.
  void castBare(std::vector<float>& t, int threads = 0, bool packets = false) const;

  const CameraModel& camera() const { return camera_; }

private:
  struct Impl;
  CameraModel camera_;
  std::unique_ptr<Impl> impl_;
};

/// \brief The bin, the table and every object of `scene` as bodies.
std::vector<Body> bodiesOf(const Scene& scene, const Catalog& catalog);

/// \brief Renders `scene` with its camera.
Frame renderScene(const Scene& scene, const Catalog& catalog, const RenderOptions& options = {});

}  // namespace pilepick
