#pragma once
/// \file
/// \brief Each segment's whole shape: its class's catalog mesh, placed where it best explains
/// what the camera saw. The hidden part of an object then comes from the object's own shape,
/// and which object lies on which can be tested on the shapes, as the simulator's truth is.
#include <map>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "pilepick/core/camera.h"
#include "pilepick/core/image.h"
#include "pilepick/core/mesh.h"
#include "pilepick/core/segments.h"
#include "pilepick/decision/bin_geometry.h"
#include "pilepick/decision/shape_heights.h"

namespace pilepick {

/// \brief What the camera saw: its model and the Z-depth of every pixel (NaN or <= 0 where
/// there is no return).
struct CameraView {
  const CameraModel* camera = nullptr;
  const Image<float>* depth = nullptr;
};

/// \brief How the fit searches and what it weighs.
struct ShapeFitParams {
  double spacing = 0.006;       ///< model surface samples about this far apart (m)
  double cell = 0.003;          ///< closest-sample grid cell (m)
  double reach = 0.025;         ///< seen points farther than this from the model are not matched (m)
  int yaw_steps = 4;            ///< start headings per upward axis (six axes), from the seen points' main one
  int coarse_iterations = 6;    ///< steps for every start
  int fine_iterations = 12;     ///< more steps for the best `kept` starts
  int kept = 3;
  double free_margin = 0.006;   ///< a shape this far in front of a seen surface contradicts it (m)
  double push_reach = 0.02;     ///< parts at most this far in front are pushed back along their ray (m)
  double mask_weight = 0.5;     ///< pull of parts outside the full mask, against the seen points
  int mask_reach_px = 60;       ///< ... from at most this many pixels outside it
  int min_points = 15;          ///< segments with fewer seen points are not fitted
  int max_points = 300;         ///< seen points used, evenly picked
  int max_checks = 300;         ///< model samples checked against the view per step, evenly picked
  double inlier_distance = 0.005;  ///< seen points at most this far from the shape are its inliers (m)
};

/// \brief One segment's fitted shape.
struct ShapeFit {
  bool fitted = false;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< world_T_object of the class mesh
  double residual = 0;      ///< RMS distance of the seen points to the shape (m), each capped at `reach`
  double in_front = 0;      ///< share of the shape in front of a surface the camera saw
  double outside_mask = 0;  ///< share of the shape that projects outside the segment's full mask
  double below_floor = 0;   ///< share of the shape below the bin floor
  double inlier_share = 0;     ///< share of the seen points within `inlier_distance` of the shape
  double inlier_residual = 0;  ///< their RMS distance (m): the fit's misfit without the points it does not explain
  TriangleMesh mesh;        ///< the class mesh at `pose` (world); empty when not fitted
};

/// \brief The fits of one frame's segments and which fitted shape lies on which.
struct ShapeFits {
  std::vector<ShapeFit> fits;                ///< [i]: segment i
  std::vector<std::vector<int>> blockers;    ///< [i]: fitted shapes above i (directBlockers, 2 mm)
  std::vector<std::vector<int>> clear_blockers;  ///< [i]: the same with 1 cm to spare
  std::vector<ShapeHeights> heights;         ///< [i]: the fitted shape's top and bottom; empty when not fitted
};

/// \brief Fits class meshes to segments. Point-to-plane ICP (with a tenth of point-to-point)
/// from the seen points to the shape's surface, from six upward axes times `yaw_steps`
/// headings (from the seen points' main direction); parts of the shape in front of a seen
/// surface are pushed back along their ray, parts outside the full mask pulled in, parts
/// below the floor up. The
/// start that ends with the lowest combined misfit (residual, in-front, outside-mask and
/// below-floor shares) wins. Deterministic.
class ShapeFitter {
public:
  /// \brief A fitter for the classes of `class_meshes` (class id -> mesh, centred on its
  /// bounds). Throws std::invalid_argument when a parameter is not positive.
  explicit ShapeFitter(const std::map<int, TriangleMesh>& class_meshes, const ShapeFitParams& params = {});
  ~ShapeFitter();
  ShapeFitter(ShapeFitter&&) noexcept;
  ShapeFitter& operator=(ShapeFitter&&) noexcept;

  /// \brief The fit of one segment; not fitted when its class has no mesh or it shows too
  /// few points. `bin` may be null (no floor).
  ShapeFit fit(const Segment& segment, const CameraView& view, const BinGeometry* bin) const;

  /// \brief Every segment's fit and the stacking of the fitted shapes, the segments on up to
  /// `threads` threads (0: one per core); the result does not depend on them.
  ShapeFits fitAll(const Segments& segments, const CameraView& view, const BinGeometry* bin, int threads = 1) const;

  const ShapeFitParams& params() const { return params_; }

private:
  struct Model;
  struct Lazy;
  std::map<int, std::unique_ptr<Lazy>> models_;
  ShapeFitParams params_;
};

}  // namespace pilepick
