// Grasps by a part of a rendered object: what the jaws take when the whole is too wide.
#include <gtest/gtest.h>

#include <cmath>

#include "pilepick/core/camera.h"
#include "pilepick/core/grasp_check.h"
#include "pilepick/decision/grasp_estimator.h"
#include "pilepick/scene/shapes.h"
#include "pilepick/sensor/depth_camera.h"
#include "catalog_objects.h"

using namespace pilepick;

namespace {

struct Seen {
  TriangleMesh mesh;  // the object in the world
  Segment segment;    // what the camera above sees of it
};

// The catalog's `name` turned by `turn` and set on the floor at the origin, seen from 0.6 m
// above: the segment of its seen points, its true bounds as the full box.
Seen onTheFloor(const std::string& name, const Eigen::Matrix3d& turn) {
  const ObjectClass& cls = *pilepick::testing::projectCatalog().find(name);
  Seen s;
  s.mesh = transformed(cls.mesh, Eigen::Isometry3d(turn));
  const Eigen::AlignedBox3f b = bounds(s.mesh);
  const Eigen::Vector3d lift(-0.5 * (b.min().x() + b.max().x()), -0.5 * (b.min().y() + b.max().y()), -b.min().z());
  s.mesh = transformed(s.mesh, Eigen::Isometry3d(Eigen::Translation3d(lift)));
  const Eigen::AlignedBox3f box = bounds(s.mesh);

  CameraModel camera;
  camera.near = 0.1;
  camera.far = 2.0;
  camera.pose = lookAt({0.02, -0.03, 0.6}, {0, 0, 0});
  Body object;
  object.mesh = s.mesh;
  object.local_box = box;
  object.instance = 1;
  object.class_name = name;
  Body floor;
  floor.mesh = transformed(shapes::box(0.6, 0.6, 0.02), Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.01)));
  floor.local_box = bounds(floor.mesh);
  floor.instance = 2;
  const Frame frame = DepthCamera(camera, {object, floor}).render();
  const auto visible = frame.visibleMask(0);
  Segment& seg = s.segment;
  seg.class_name = name;
  for (int v = 0; v < camera.height; ++v)
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3d c(frame.cloud.at(u, v, 0), frame.cloud.at(u, v, 1), frame.cloud.at(u, v, 2));
      if (visible.at(u, v) && c.allFinite()) seg.points.push_back((camera.pose * c).cast<float>());
    }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  seg.top = Eigen::Vector3d::Constant(-1);
  for (const auto& p : seg.points) {
    sum += p.cast<double>();
    if (p.z() > seg.top.z()) seg.top = p.cast<double>();
  }
  seg.centroid = sum / static_cast<double>(seg.points.size());
  seg.full_box.center = 0.5 * (box.min() + box.max()).cast<double>();
  seg.full_box.size = (box.max() - box.min()).cast<double>();
  return s;
}

}  // namespace

TEST(PartGrasps, AMugOnItsSideTooWideForTheJawsIsTakenByItsHandle) {
  // 82 mm across its body, wider than the 80 mm the jaws open; lying with its handle up
  // (the mug's axis along world x, the handle's side up).
  const Eigen::Matrix3d handle_up = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Seen mug = onTheFloor("mug", handle_up);
  const GripperModel gripper;
  const auto candidates = GraspEstimator(gripper).estimate(mug.segment, 0, nullptr);
  const GraspCandidate* best = bestGrasp(candidates);
  ASSERT_NE(best, nullptr) << rejectionSummary(candidates);
  EXPECT_EQ(best->tool, Tool::Jaws);
  EXPECT_LT(best->width, 0.03) << "not across the handle's tube";
  EXPECT_GT(best->pose.translation().z(), 0.082) << "the fingertips come down onto the body";
  const TriangleMesh floor = transformed(shapes::box(0.6, 0.6, 0.01), Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.005)));
  const GraspCheck check = checkGrasp(*best, gripper, 0, {mug.mesh}, {floor});
  EXPECT_TRUE(check.valid()) << check.reason;
}
