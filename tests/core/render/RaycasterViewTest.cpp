// SPDX-License-Identifier: MIT
// The view features a VTK render window needs (RenderSettings.h, RenderContract.h): the camera's window
// centre, the volume placement matrix, world clip planes, the opaque-geometry depth limit, the abort
// check and subsampled frames without upsampling. Each against the reference renderer (same contract
// in double) and for exactness (accelerations on vs off, bit-identical), plus an invariant each.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/render/Raycaster.h"
#include "core/render/RenderContract.h"
#include "core/util/Error.h"
#include "tests/reference/ImageMetrics.h"
#include "tests/reference/ReferenceRenderer.h"
#include "tests/support/EngineChecks.h"
#include "tests/support/TestScenes.h"

namespace tessera::render {
namespace {

using Case = testing::EngineCase;

Case sphere(int size = 48) {
  volume::FixtureSpec spec;
  spec.name = "sphere";
  spec.dims = {40, 36, 30};
  spec.spacing = {1.0, 1.1, 1.3};
  Case c;
  c.volume = std::make_shared<volume::Volume>(volume::makeFixture(spec));
  c.tf = testing::bandTF(0.2 * 255, 1.0 * 255);
  c.appearance = testing::appearance(true, 0.6);
  c.view = testing::orbitView(c.volume->geometry(), 25.0, 15.0, false, size);
  return c;
}

Image engine(const Case& c, bool accelerations = true, int subsample = 1, bool upsample = true) {
  EngineOptions o = testing::checkOptions(accelerations);
  o.subsample = subsample;
  o.upsample = upsample;
  return testing::renderEngine(c, o);
}

// Engine vs reference and on vs off; returns the engine image.
Image check(const Case& c, const char* what) { return testing::checkAgainstReference(c, what); }

double coverage(const Image& img) {
  double a = 0.0;
  for (std::size_t p = 0; p < img.rgba.size() / 4; ++p) a += img.rgba[p * 4 + 3];
  return a / double(img.rgba.size() / 4);
}

TEST(RaycasterView, WindowCentreShiftsTheImage) {
  Case c = sphere();
  const Image centred = check(c, "centred");
  ASSERT_GT(coverage(centred), 0.05);
  // Window centre (0.5, 0): the window moves right by a quarter of the image (12 of 48 pixels), so the
  // image content moves left by 12 pixels.
  c.view.camera.windowCenter = glm::dvec2(0.5, 0.0);
  const Image shifted = check(c, "window centre");
  double worst = 0.0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x + 12 < 48; ++x)
      for (int ch = 0; ch < 4; ++ch)
        worst = std::max(worst, double(std::abs(shifted.pixel(x, y)[ch] - centred.pixel(x + 12, y)[ch])));
  EXPECT_LT(worst, 1e-5);
}

TEST(RaycasterView, VolumeMatrixEqualsMovingTheGeometry) {
  Case c = sphere();
  glm::dmat4 m(1.0);
  const double a = glm::radians(30.0);
  m[0] = glm::dvec4(std::cos(a), std::sin(a), 0, 0);
  m[1] = glm::dvec4(-std::sin(a), std::cos(a), 0, 0);
  m = m * glm::dmat4(glm::dvec4(1.2, 0, 0, 0), glm::dvec4(0, 0.8, 0, 0), glm::dvec4(0, 0, 1.0, 0),
                     glm::dvec4(5.0, -3.0, 2.0, 1.0));
  c.view.volumeToWorld = m;
  const Image placed = check(c, "placed by matrix");
  // The same placement written into the geometry itself gives the same image.
  Case moved = c;
  auto v = std::make_shared<volume::Volume>(*c.volume);
  v->geometry() = placedGeometry(c.volume->geometry(), m);
  moved.volume = v;
  moved.view.volumeToWorld = glm::dmat4(1.0);
  EXPECT_LT(reference::maxAbs(placed, engine(moved)), 1e-4);
  EXPECT_GT(reference::maxAbs(placed, engine(sphere())), 0.1) << "the matrix must move the volume";
}

TEST(RaycasterView, ClipPlanesCutTheVolume) {
  Case c = sphere();
  const glm::dvec3 centre = c.volume->geometry().centre();
  const double whole = coverage(check(c, "whole"));
  c.view.clipPlanes = {{centre, glm::normalize(glm::dvec3(1, 0.2, -0.3))}};
  const double half = coverage(check(c, "one plane"));
  EXPECT_LT(half, 0.8 * whole);
  EXPECT_GT(half, 0.2 * whole);
  // Two opposite planes through the same point leave only the plane itself: each ray through it grazes
  // a segment of zero length and takes one sample there (RenderContract.h: grazingSample) - a faint
  // disc, one step's opacity, far below the whole.
  c.view.clipPlanes.push_back({centre, -c.view.clipPlanes[0].normal});
  const double plane = coverage(check(c, "opposite planes"));
  EXPECT_LT(plane, 0.1 * whole);
  EXPECT_GT(plane, 0.0);
}

TEST(RaycasterView, DepthLimitStopsRaysLikeAClipPlane) {
  // Parallel rays along the view direction: a depth limit of D everywhere is the clip plane at depth D.
  Case c = sphere();
  c.view.camera.parallel = true;
  const Camera& cam = c.view.camera;
  const double d = std::floor(glm::dot(c.volume->geometry().centre() - cam.position, cam.forward())) + 0.3;
  Case limited = c;
  limited.view.depthLimit.assign(std::size_t(c.view.width) * c.view.height, float(d));
  // Pixels of the left half have nothing in the way.
  for (int y = 0; y < c.view.height; ++y)
    for (int x = 0; x < c.view.width / 2; ++x)
      limited.view.depthLimit[std::size_t(y) * c.view.width + x] = std::numeric_limits<float>::infinity();
  const Image img = check(limited, "depth limit");
  Case clipped = c;
  clipped.view.clipPlanes = {{cam.position + d * cam.forward(), -cam.forward()}};
  const Image cut = engine(clipped), whole = engine(c);
  double worst = 0.0;
  for (int y = 0; y < c.view.height; ++y)
    for (int x = 0; x < c.view.width; ++x)
      for (int ch = 0; ch < 4; ++ch) {
        const Image& expected = x < c.view.width / 2 ? whole : cut;
        worst = std::max(worst, double(std::abs(img.pixel(x, y)[ch] - expected.pixel(x, y)[ch])));
      }
  EXPECT_LT(worst, 1e-5);
  EXPECT_GT(reference::maxAbs(cut, whole), 0.1);
}

TEST(RaycasterView, NonFiniteDepthLimitMeansNothingInTheWay) {
  Case c = sphere();
  Case nan = c;
  nan.view.depthLimit.assign(std::size_t(c.view.width) * c.view.height, std::numeric_limits<float>::quiet_NaN());
  EXPECT_TRUE(reference::identical(engine(nan), engine(c)));
  Case wrong = c;
  wrong.view.depthLimit.assign(7, 1.0f);
  EXPECT_THROW(engine(wrong), util::Error);
}

TEST(RaycasterView, AbortStopsTheFrameAndTheNextFrameIsWhole) {
  Case c = sphere(64);
  EngineOptions o;
  o.threads = 2;
  o.brickSize = 8;
  Raycaster r(o);
  r.setVolume(c.volume);
  r.setTransferFunction(c.tf);
  int polls = 0;
  r.render(c.appearance, c.view, [&] { return ++polls > 1; });
  EXPECT_TRUE(r.lastStats().aborted);
  const Image again = r.render(c.appearance, c.view);
  EXPECT_FALSE(r.lastStats().aborted);
  EXPECT_TRUE(reference::identical(again, engine(c, true))) << "an aborted frame must leave no queued rays behind";
}

TEST(RaycasterView, SubsampledFrameWithoutUpsamplingHoldsTheRaysOnly) {
  Case c = sphere(50);
  const Image low = engine(c, true, 3, false);
  ASSERT_EQ(low.width, 17);
  ASSERT_EQ(low.height, 17);
  // Pixel (i, j) is the ray through ((i + 0.5) 3, (j + 0.5) 3): the full-resolution pixel there when
  // that lands on a pixel centre (odd k: always).
  const Image full = engine(c);
  double worst = 0.0;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i)
      for (int ch = 0; ch < 4; ++ch) worst = std::max(worst, double(std::abs(low.pixel(i, j)[ch] - full.pixel(3 * i + 1, 3 * j + 1)[ch])));
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace tessera::render
