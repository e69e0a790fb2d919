// SPDX-License-Identifier: MIT
// Cameras at the edges of what a viewer can ask for, each against the reference renderer and for
// exactness, in every blend mode (EngineChecks.h): the eye on the box's faces, edges and corners, an eye a thousandth of a
// millimetre from the volume or inside a voxel, a volume a few pixels wide, view angles of 1 and 170
// degrees, parallel scales of a micrometre and of 100 m, rays exactly through brick corners and
// edges, and rays that touch the box in a single point.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/render/Raycaster.h"
#include "tests/reference/ImageMetrics.h"
#include "tests/support/EngineChecks.h"
#include "tests/support/TestScenes.h"

namespace tessera::render {
namespace {

using testing::checkEveryBlendMode;
using testing::EngineCase;
using testing::totalAlpha;

// A 32^3 sphere in 1 mm voxels: the voxel-centre box is [0, 31]^3 in world coordinates, and with the
// checks' 8-voxel bricks, brick faces lie on the planes 8, 16 and 24 of each axis.
EngineCase cube32(double opacity = 0.0) {
  EngineCase e = testing::sphereCase({32, 32, 32}, glm::dvec3(1.0), volume::VoxelType::UInt16);
  if (opacity > 0.0) e.tf.opacity = {{0, opacity}};  // every voxel visible, the box itself shows
  return e;
}

void lookAt(Camera& c, const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up = {0, 0, 1}) {
  c.position = eye;
  c.focalPoint = target;
  c.viewUp = up;
}

std::string str(const glm::dvec3& p) {
  std::ostringstream s;
  s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return s.str();
}

TEST(CameraExtremes, EyeOnTheBoxFacesEdgesAndCorners) {
  // The eye exactly on the box: a face centre, the middle of an edge, a corner, each looking inwards
  // (rays start at t = 0 on the surface) and outwards along the face (rays that only graze it).
  for (const glm::dvec3 eye : {glm::dvec3(0.0, 15.5, 15.5), glm::dvec3(31.0, 31.0, 15.5), glm::dvec3(31.0)}) {
    EngineCase in = cube32(0.05);
    in.view.camera.viewAngle = 100.0;
    lookAt(in.view.camera, eye, glm::dvec3(15.5, 15.5, 16.0));
    checkEveryBlendMode(in, "eye on the surface at " + str(eye) + ", looking in");
    EngineCase along = cube32(0.05);
    along.view.camera.viewAngle = 60.0;
    lookAt(along.view.camera, eye, eye + glm::dvec3(0, 1, 0) * (eye.y > 16 ? -1.0 : 1.0), {1, 0, 0});
    checkEveryBlendMode(along, "eye on the surface at " + str(eye) + ", looking along it");
  }
}

TEST(CameraExtremes, EyeAThousandthOfAMillimetreAwayOrInsideAVoxel) {
  // Perspective rays start at the eye: there is no near plane, so an eye inside a voxel samples that
  // voxel from t = 0. Just outside a face, on a voxel centre, beside a brick corner (8, 8, 8).
  for (const glm::dvec3 eye : {glm::dvec3(-1e-3, 15.5, 15.5), glm::dvec3(12.0, 9.0, 20.0),
                               glm::dvec3(8.0 + 1e-6, 8.0 - 1e-6, 8.0 + 1e-6), glm::dvec3(15.501, 15.499, 15.5)}) {
    EngineCase e = cube32(0.04);
    e.view.camera.viewAngle = 120.0;
    lookAt(e.view.camera, eye, eye + glm::dvec3(0.6, 0.7, 0.4));
    const Image im = checkEveryBlendMode(e, "eye at " + str(eye))[0];
    EXPECT_GT(totalAlpha(im), 1.0) << "eye at " << str(eye);
  }
}

TEST(CameraExtremes, FarAwayVolumeIsAFewPixelsWide) {
  // At 1.6 m with a 30 degree angle the 31 mm box is about 2.3 of 64 pixels wide; at 1 km it is a
  // thousandth of a pixel and most likely no ray meets it. Either way: the reference's pixels.
  for (const double distance : {1600.0, 1e6}) {
    EngineCase e = cube32(0.3);
    e.view = testing::orbitView(e.volume->geometry(), 30.0, 20.0, false, 64);
    const glm::dvec3 dir = glm::normalize(e.view.camera.position - e.view.camera.focalPoint);
    e.view.camera.position = e.view.camera.focalPoint + dir * distance;
    const Image im = checkEveryBlendMode(e, "eye at " + std::to_string(distance) + " mm")[0];
    EXPECT_LT(totalAlpha(im), 12.0) << "the volume covers a few pixels at most";
    if (distance < 2000.0) {
      EXPECT_GT(totalAlpha(im), 0.5) << "the volume is visible at " << distance << " mm";
    }
  }
}

TEST(CameraExtremes, ViewAnglesOfOneAnd170Degrees) {
  // 1 degree: a telephoto view from 2 m that the volume fills (nearly parallel rays, large t).
  EngineCase tele = cube32();
  const glm::dvec3 centre = tele.volume->geometry().centre();
  tele.view.camera.viewAngle = 1.0;
  lookAt(tele.view.camera, centre + glm::normalize(glm::dvec3(0.3, -1.0, 0.4)) * 2000.0, centre);
  const Image narrow = checkEveryBlendMode(tele, "view angle 1 degree")[0];
  EXPECT_GT(totalAlpha(narrow), 100.0);
  // 170 degrees, 3 mm in front of a face: the rays at the image's edges run 85 degrees off the axis,
  // nearly along the face, and cross many bricks each.
  EngineCase wide = cube32(0.05);
  wide.view.camera.viewAngle = 170.0;
  lookAt(wide.view.camera, glm::dvec3(15.5, -3.0, 15.5), glm::dvec3(15.5, 10.0, 15.5));
  const Image fisheye = checkEveryBlendMode(wide, "view angle 170 degrees")[0];
  EXPECT_GT(totalAlpha(fisheye), 10.0);
}

TEST(CameraExtremes, ParallelScalesOfAMicrometreAndOf100Metres) {
  // 1e-3 mm half-height: the whole image lies inside one cell and shows a smooth, nearly flat patch.
  EngineCase micro = cube32();
  micro.appearance.shading.enabled = false;
  micro.tf = testing::xrayRampTF(0.0, 4095.0);
  micro.view.camera.parallel = true;
  micro.view.camera.parallelScale = 1e-3;
  lookAt(micro.view.camera, glm::dvec3(10.3, -100.0, 12.7), glm::dvec3(10.3, 0.0, 12.7));
  const Image patch = checkEveryBlendMode(micro, "parallel scale 1e-3 mm")[0];
  const float first = patch.pixel(0, 0)[3];
  EXPECT_GT(first, 0.0f);
  for (std::size_t i = 3; i < patch.rgba.size(); i += 4) EXPECT_NEAR(patch.rgba[i], first, 1e-3f);
  // 1e5 mm: the box is a third of a thousandth of a pixel; whatever ray meets it, the reference agrees.
  EngineCase huge = cube32(0.3);
  huge.view = testing::orbitView(huge.volume->geometry(), 10.0, 70.0, true, 64);
  huge.view.camera.parallelScale = 1e5;
  const Image speck = checkEveryBlendMode(huge, "parallel scale 1e5 mm")[0];
  EXPECT_LE(totalAlpha(speck), 1.0);
}

// A parallel camera whose centre pixel's ray runs through `through` along `dir` (odd image size: the
// centre pixel's centre is the focal point).
View rayThrough(const glm::dvec3& through, const glm::dvec3& dir, const glm::dvec3& up, double halfHeight) {
  View v;
  v.width = v.height = 33;
  v.camera.parallel = true;
  v.camera.parallelScale = halfHeight;
  lookAt(v.camera, through - 200.0 * glm::normalize(dir), through, up);
  return v;
}

TEST(CameraExtremes, RaysExactlyThroughBrickCornersAndEdges) {
  // Along the diagonal through the brick corners (8, 8, 8), (16, 16, 16) and (24, 24, 24); in the brick
  // face plane z = 16 along (1, 1, 0) through the brick edges x = y = 8k; along z through the brick
  // edge x = y = 16, with pixel centres on the brick grid (one pixel per voxel).
  const View views[] = {rayThrough(glm::dvec3(16.0), {1, 1, 1}, {0, 0, 1}, 16.5),
                        rayThrough(glm::dvec3(16.0), {1, 1, 0}, {0, 0, 1}, 16.5),
                        rayThrough(glm::dvec3(16.0), {0, 0, 1}, {0, 1, 0}, 16.5)};
  const char* names[] = {"diagonal through brick corners", "in a brick face through brick edges",
                         "along a brick edge"};
  for (int i = 0; i < 3; ++i) {
    EngineCase e = cube32(0.05);
    e.view = views[i];
    e.appearance.sampleDistance = 1.0;
    const Image im = checkEveryBlendMode(e, names[i])[0];
    EXPECT_GT(im.pixel(16, 16)[3], 0.5f) << names[i] << ": the centre ray crosses the whole volume";
  }
}

TEST(CameraExtremes, RaysTouchingTheBoxInOnePoint) {
  // Along (1, -1, 0) in the top face's plane z = 31 through the corner (31, 31, 31): the centre ray
  // meets the box only there, rays to one side cross a corner of the top face, rays above miss.
  // Along (1, -1, 1) through the same corner, the centre ray touches the box at the corner alone.
  const glm::dvec3 corner(31.0);
  for (const glm::dvec3 dir : {glm::dvec3(1, -1, 0), glm::dvec3(1, -1, 1)}) {
    EngineCase e = cube32(0.05);
    e.view = rayThrough(corner, dir, glm::dvec3(0, 0, 1) - glm::dot(glm::dvec3(0, 0, 1), glm::normalize(dir)) * glm::normalize(dir), 4.0);
    const Image im = checkEveryBlendMode(e, "touching the corner along " + str(dir))[0];
    EXPECT_LT(im.pixel(16, 16)[3], 0.05f) << "a single point of contact contributes one sample at most";
    EXPECT_EQ(im.pixel(16, 0)[3], 0.0f) << "rays above the corner miss";
    EXPECT_GT(totalAlpha(im), 1.0) << "rays beside the corner cross the box";
  }
}

}  // namespace
}  // namespace tessera::render
