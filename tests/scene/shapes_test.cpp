#include <gtest/gtest.h>

#include "pilepick/scene/shapes.h"

using namespace pilepick;

TEST(Shapes, CylinderVolumeApproachesAnalytic) {
  const TriangleMesh c = shapes::cylinder(0.05, 0.2, 96);
  EXPECT_TRUE(isClosed(c));
  const double exact = M_PI * 0.05 * 0.05 * 0.2;
  EXPECT_NEAR(signedVolume(c) / exact, 1.0, 0.002);  // inscribed 96-gon: 0.9993
}

TEST(Shapes, VesselIsAClosedShellWithACavity) {
  const TriangleMesh v = shapes::vessel(0.03, 0.03, 0.1, 0.005, 0, 64);
  EXPECT_TRUE(isClosed(v));
  const double outer = M_PI * 0.03 * 0.03 * 0.1, cavity = M_PI * 0.025 * 0.025 * 0.095;
  EXPECT_NEAR(signedVolume(v), outer - cavity, 0.02 * (outer - cavity));
}

TEST(Shapes, RejectsImpossibleParameters) {
  EXPECT_THROW(shapes::vessel(0.03, 0.03, 0.1, 0.02, 0, 32), std::invalid_argument);
  EXPECT_THROW(shapes::revolution({{1, 0}, {1, 1}, {0, 1}}, 16), std::invalid_argument);
}
