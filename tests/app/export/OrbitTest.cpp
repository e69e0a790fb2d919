// SPDX-License-Identifier: MIT
// Orbit cameras and frame names.
#include "app/export/Orbit.h"

#include <gtest/gtest.h>

#include "core/render/CameraFit.h"

namespace tessera::exporting {
namespace {

void expectNear(const glm::dvec3& a, const glm::dvec3& b) {
  EXPECT_LT(glm::length(a - b), 1e-9)
      << a.x << "," << a.y << "," << a.z << " vs " << b.x << "," << b.y << "," << b.z;
}

TEST(Orbit, RotatesTheEyeAboutViewUpThroughTheFocalPoint) {
  volume::Geometry g;
  g.dims = {20, 30, 40};
  g.origin = {5, -3, 2};
  const render::Camera base = render::fitCamera(g, "anterior", 1.0, 0.0, 0.0, false, 30.0);
  for (const double degrees : {15.0, 90.0, 200.0}) {
    const render::Camera c = orbitCamera(base, degrees);
    // CameraFit's azimuth is the same rotation, so the sense agrees.
    expectNear(c.position, render::fitCamera(g, "anterior", 1.0, degrees, 0.0, false, 30.0).position);
    EXPECT_NEAR(glm::length(c.position - c.focalPoint), glm::length(base.position - base.focalPoint), 1e-9);
    EXPECT_EQ(c.focalPoint, base.focalPoint);
    EXPECT_EQ(c.viewUp, base.viewUp);
    EXPECT_EQ(c.viewAngle, base.viewAngle);
  }
  expectNear(orbitCamera(base, 360.0).position, base.position);
  EXPECT_DOUBLE_EQ(orbitAngle(3, 12), 90.0);
}

TEST(Orbit, FramesAreNumberedBesideTheFile) {
  EXPECT_EQ(orbitFrameFile("out/turn.png", 0, 36), std::filesystem::path("out/turn_0000.png"));
  EXPECT_EQ(orbitFrameFile("out/turn.tif", 35, 36), std::filesystem::path("out/turn_0035.tif"));
  EXPECT_EQ(orbitFrameFile("a.b.exr", 7, 12000), std::filesystem::path("a.b_00007.exr"));
}

}  // namespace
}  // namespace tessera::exporting
