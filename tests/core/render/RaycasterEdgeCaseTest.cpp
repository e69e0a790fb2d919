// SPDX-License-Identifier: MIT
// Numerical edge cases of the engine, each checked two ways: against the reference renderer (same
// contract in double precision) and for exactness (every acceleration on vs all off, bit-identical).
// Axis-aligned rays through voxel planes, tiny and flat volumes, extreme and anisotropic spacing, an
// oblique direction matrix, a far-away origin (float precision), NaN / Inf voxels, a camera inside.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/render/Raycaster.h"
#include "core/render/RenderContract.h"
#include "tests/reference/ImageMetrics.h"
#include "tests/reference/ReferenceRenderer.h"
#include "tests/support/EngineChecks.h"
#include "tests/support/TestScenes.h"

namespace tessera::render {
namespace {

using testing::checkAgainstReference;
using testing::checkEveryBlendMode;
using testing::EngineCase;
using testing::parallelAlongZ;
using testing::renderEngine;
using testing::sphereCase;
using testing::totalAlpha;

TEST(EdgeCases, AxisAlignedRaysThroughVoxelPlanes) {
  // Parallel rays along each axis; pixel centres land exactly on voxel centres and brick faces.
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      EngineCase e = sphereCase({32, 32, 32}, glm::dvec3(1.0));
      Camera& c = e.view.camera;
      c.parallel = true;
      c.focalPoint = glm::dvec3(15.5);
      glm::dvec3 d(0.0);
      d[axis] = sign;
      c.position = c.focalPoint - 100.0 * d;
      c.viewUp = axis == 2 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
      c.parallelScale = 16.0;  // 32 pixels over 32 voxels: one ray per voxel column, through voxel planes
      e.view.width = e.view.height = 32;
      e.appearance.sampleDistance = 1.0;  // samples on voxel centres
      const Image im = checkEveryBlendMode(e, "axis " + std::to_string(axis) + " sign " + std::to_string(sign))[0];
      EXPECT_GT(totalAlpha(im), 50.0);
    }
}

// A constant volume has a zero gradient everywhere: it must stay unlit (regression: the float
// threshold underflowed to 0 and zero gradients were shaded as facing the light).
TEST(EdgeCases, ConstantVolumeStaysUnlit) {
  EngineCase e = sphereCase({12, 12, 12}, glm::dvec3(1.0));
  e.volume->updateRange();
  std::fill(e.volume->bytes(), e.volume->bytes() + e.volume->byteSize(), std::byte{0});
  e.volume->updateRange();
  e.tf.opacity = {{0, 0.5}};
  const Image im = checkAgainstReference(e, "constant volume");
  Appearance unshaded = e.appearance;
  unshaded.shading.enabled = false;
  Raycaster rc;
  rc.setVolume(e.volume);
  rc.setTransferFunction(e.tf);
  EXPECT_TRUE(reference::identical(im, rc.render(unshaded, e.view))) << "zero gradients must not be lit";
}

TEST(EdgeCases, TinyAndFlatVolumes) {
  for (glm::ivec3 d : {glm::ivec3(1, 1, 1), glm::ivec3(2, 2, 2), glm::ivec3(1, 7, 1), glm::ivec3(9, 9, 1),
                       glm::ivec3(31, 33, 2), glm::ivec3(3, 65, 63)}) {
    EngineCase e = sphereCase(d, glm::dvec3(1.0));
    e.tf.opacity = {{0, 0.5}};  // everything visible, so flat boxes show whatever they can
    checkEveryBlendMode(e, "dims " + std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z));
  }
}

TEST(EdgeCases, ExtremeAndAnisotropicSpacing) {
  for (glm::dvec3 s : {glm::dvec3(1e-4), glm::dvec3(1e4), glm::dvec3(0.1, 0.1, 10.0), glm::dvec3(3.0, 0.2, 0.7)}) {
    EngineCase e = sphereCase({24, 20, 16}, s);
    if (s.z / s.x > 10.0) {  // a needle 2.3 mm wide and 150 mm long: look at its middle from the front
      Camera& c = e.view.camera;
      c.parallel = true;
      c.focalPoint = e.volume->geometry().centre();
      c.position = c.focalPoint - glm::dvec3(0, 500, 0);
      c.viewUp = glm::dvec3(0, 0, 1);
      c.parallelScale = 2.0;
    }
    const std::string what = "spacing " + std::to_string(s.x) + "," + std::to_string(s.y) + "," + std::to_string(s.z);
    const Image im = checkEveryBlendMode(e, what)[0];
    EXPECT_GT(totalAlpha(im), 10.0) << what;
  }
}

TEST(EdgeCases, ObliqueDirectionAndFarOrigin) {
  EngineCase e = sphereCase({24, 24, 24}, glm::dvec3(0.8, 0.8, 1.6), volume::VoxelType::Int16);
  const double a = 0.5;
  e.volume->geometry().direction = glm::dmat3(glm::dvec3(std::cos(a), std::sin(a), 0), glm::dvec3(-std::sin(a), std::cos(a), 0),
                                              glm::dvec3(0, 0, 1));
  e.view = testing::orbitView(e.volume->geometry(), 40.0, -20.0, false, 48);
  checkEveryBlendMode(e, "oblique");
  // The same scene 1e6 mm away: the engine works relative to each ray's first sample.
  e.volume->geometry().origin = glm::dvec3(1e6, -2e6, 5e5);
  e.view = testing::orbitView(e.volume->geometry(), 40.0, -20.0, false, 48);
  const Image far = checkEveryBlendMode(e, "origin at 1e6 mm", 5e-3, 0.1)[0];
  EXPECT_GT(totalAlpha(far), 10.0);
}

TEST(EdgeCases, NonFiniteFloatVoxels) {
  EngineCase e = sphereCase({20, 20, 20}, glm::dvec3(1.0), volume::VoxelType::Float32);
  float* p = e.volume->data<float>();
  for (std::size_t i = 0; i < e.volume->voxelCount(); i += 37) p[i] = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 5; i < e.volume->voxelCount(); i += 101) p[i] = std::numeric_limits<float>::infinity();
  for (std::size_t i = 9; i < e.volume->voxelCount(); i += 211) p[i] = -std::numeric_limits<float>::infinity();
  e.volume->updateRange();
  ASSERT_TRUE(e.volume->hasNonFinite());
  const Image im = checkEveryBlendMode(e, "NaN / Inf voxels")[0];
  EXPECT_GT(totalAlpha(im), 10.0);
}

TEST(EdgeCases, CameraInsideAndGrazing) {
  EngineCase e = sphereCase({40, 40, 40}, glm::dvec3(1.0), volume::VoxelType::UInt16);
  e.view.camera.position = glm::dvec3(19.5, 10.0, 21.0);  // inside the box
  e.view.camera.focalPoint = glm::dvec3(19.5, 30.0, 19.0);
  e.view.camera.viewAngle = 120.0;
  checkEveryBlendMode(e, "camera inside");
  // Parallel rays grazing the box's top face: the top row of pixels lies on the face plane.
  EngineCase g = sphereCase({40, 40, 40}, glm::dvec3(1.0), volume::VoxelType::UInt16);
  g.tf.opacity = {{0, 0.3}};
  Camera& c = g.view.camera;
  c.parallel = true;
  c.position = glm::dvec3(19.5, -50.0, 19.5);
  c.focalPoint = glm::dvec3(19.5, 0.0, 19.5);
  c.viewUp = glm::dvec3(0, 0, 1);
  c.parallelScale = 19.5 * 40.0 / 39.0;  // pixel rows at z = 0 .. 39 exactly
  g.view.width = g.view.height = 40;
  checkEveryBlendMode(g, "grazing rays");
}

// Nearest-neighbour reconstruction (and its nearest-grid-point gradient), shaded, every blend mode.
TEST(EdgeCases, NearestInterpolationEveryBlendMode) {
  for (BlendMode m : {BlendMode::Composite, BlendMode::Maximum, BlendMode::Minimum, BlendMode::Average}) {
    EngineCase e = sphereCase({33, 29, 31}, glm::dvec3(0.9, 1.0, 1.3), volume::VoxelType::Int16);
    e.appearance.interpolation = Interpolation::Nearest;
    e.appearance.blend = m;
    if (m == BlendMode::Minimum) e.tf.opacity = {{0, 0.6}, {4095, 0.1}};  // the minimum is the empty outside
    e.view = testing::orbitView(e.volume->geometry(), 70.0, 25.0, true, 48);
    const Image im = checkAgainstReference(e, "nearest, blend " + std::to_string(int(m)));
    EXPECT_GT(totalAlpha(im), 10.0);
  }
}

// A sample distance far below a voxel: each ray takes its first kMaxSamplesPerRay samples and stops
// (RenderContract.h), in the engine and the reference alike, instead of running for minutes.
TEST(EdgeCases, SampleBudgetPerRayIsCapped) {
  auto vol = testing::fixture("constant", {16, 16, 64}, volume::VoxelType::Float32);
  transfer::TransferFunction tf;
  tf.color = {{0.0, {1.0, 1.0, 1.0}}};
  tf.opacity = {{0.0, 0.01}, {1.0, 0.01}};  // 0.01 per mm everywhere
  Appearance a = testing::appearance(false, 1e-5);  // 1e-5 mm: 6.4 million samples through 64 mm
  a.opacityUnitDistance = 1.0;
  a.terminationThreshold = 1.0;
  const View view = parallelAlongZ(vol->geometry().centre(), 100.0, 4, 4.0);
  const Image im = renderEngine(vol, tf, a, view);
  // The first 2^20 samples cover 10.49 mm of the 63 mm: alpha 1 - 0.99^10.49 = 0.100, not 0.47.
  const double expected = 1.0 - std::pow(0.99, double(kMaxSamplesPerRay) * 1e-5);
  EXPECT_NEAR(im.pixel(2, 2)[3], expected, 2e-3);
  const Image ref = reference::renderReference(*vol, tf, a, view, 2);
  EXPECT_NEAR(ref.pixel(2, 2)[3], expected, 1e-6);
}

// Large single dimensions. A volume one voxel thick along an axis has a voxel-centre box of zero
// thickness there: every ray through it grazes the box (RenderContract.h: grazingSample) and takes one
// sample on the plane, so the slice shows as one step's opacity (and must not be garbage); one voxel
// thick along two axes, a line no ray meets, nothing shows; two voxels thick, it shows with its depth.
TEST(EdgeCases, WideFlatAndLongThinVolumes) {
  for (glm::ivec3 d : {glm::ivec3(2048, 2048, 1), glm::ivec3(1, 1, 4096), glm::ivec3(2048, 2048, 2),
                       glm::ivec3(2, 2, 4096), glm::ivec3(4096, 2, 2)}) {
    EngineCase e = sphereCase(d, glm::dvec3(1.0));
    e.tf.opacity = {{0, 0.5}};
    e.view = testing::orbitView(e.volume->geometry(), 20.0, 30.0, true, 32);
    if (d.x * d.y == 4 || d.y * d.z == 4) {  // a needle: look at its middle from the side, 8 mm high
      Camera& c = e.view.camera;
      c.focalPoint = e.volume->geometry().centre();
      c.position = c.focalPoint + glm::dvec3(0.3, 0.2, 0.9) * (d.z > d.x ? glm::dvec3(1, 1, 0) : glm::dvec3(0, 1, 1)) * 500.0;
      c.viewUp = d.z > d.x ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
      c.parallelScale = 4.0;
    }
    const std::string what = "dims " + std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
    const int thin = (d.x == 1) + (d.y == 1) + (d.z == 1);
    const bool flat = thin == 1;
    const Image img = checkEveryBlendMode(e, what)[0];
    const double alpha = totalAlpha(img);
    if (thin == 2)  // a line of voxel centres: no ray meets it
      EXPECT_EQ(alpha, 0.0) << what;
    else
      EXPECT_GT(alpha, 1.0) << what;
    if (flat)  // one sample of opacity 0.5 per ray at most
      for (std::size_t i = 3; i < img.rgba.size(); i += 4) EXPECT_LE(img.rgba[i], 0.5f + 1e-6f) << what;
  }
}

// More than 2^32 voxels (4.3 GB of uint8; about 9 GB with the bricks): a small bright block beyond
// voxel 2^32 must be found where it is, so no index wraps at 32 bits anywhere on the way.
TEST(EdgeCases, MoreThanTwoToThe32Voxels) {
  volume::Geometry g;
  g.dims = {2048, 2048, 1028};
  ASSERT_GT(g.voxelCount(), std::size_t(1) << 32);
  auto vol = std::make_shared<volume::Volume>(volume::VoxelType::UInt8, g);
  const glm::ivec3 at(1000, 1000, 1024);  // 2^32 voxels are 1024 slices of 2048 x 2048
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) vol->setValue(at.x + i, at.y + j, at.z + k, 255);
  ASSERT_GT(vol->linearIndex(at.x, at.y, at.z), std::size_t(1) << 32);
  vol->updateRange();
  transfer::TransferFunction tf;
  tf.color = {{0, {1, 1, 1}}};
  tf.opacity = {{0, 0.0}, {100, 0.0}, {255, 1.0}};
  Appearance a = testing::appearance(false, 0.5);
  const View view = parallelAlongZ(g.indexToWorld(glm::dvec3(at) + 1.0), 3000.0, 16, 4.0);
  const Image im = renderEngine(vol, tf, a, view);
  EXPECT_GT(im.pixel(8, 8)[3], 0.9f) << "the block beyond voxel 2^32 is where it should be";
  EXPECT_EQ(im.pixel(0, 0)[3], 0.0f);
  const Image ref = reference::renderReference(*vol, tf, a, view, 2);
  EXPECT_LT(reference::maxAbs(im, ref), 0.05);
}

}  // namespace
}  // namespace tessera::render
