// SPDX-License-Identifier: MIT
// The engine against the reference renderer on the same scene (same contract, double precision, no
// tables, no skipping), and against the analytic Marschner-Lobb field as the sample distance shrinks.
// Bounds are stated per case: RMSE and max abs error on premultiplied RGBA in [0, 1].
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "core/render/Isa.h"
#include "core/render/Raycaster.h"
#include "tests/reference/ImageMetrics.h"
#include "tests/reference/ReferenceRenderer.h"
#include "tests/support/EngineChecks.h"
#include "tests/support/TestScenes.h"

namespace tessera::render {
namespace {

using testing::appearance;
using testing::orbitView;

struct AccuracyCase {
  std::string name;
  std::function<std::shared_ptr<const volume::Volume>()> volume;
  std::function<transfer::TransferFunction()> tf;
  bool shaded;
  BlendMode blend;
  bool parallel;
  double rmseBound, maxBound;
  std::function<void(Appearance&)> setup = nullptr;  // iso values, average range
  std::function<void(View&)> lights = nullptr;       // View::lighting (default: the headlight)
};

// Light sets of VTK programs (RenderContract.h: the light model): coloured directional lights with a
// grey headlight; a positional spot and a point light with attenuation; lighting from one side only.
void colouredLights(View& v) {
  Light head;
  head.diffuse = glm::dvec3(0.6);
  head.specular = glm::dvec3(0.6);
  Light blue;
  blue.kind = LightKind::Directional;
  blue.direction = {1.0, -0.5, 0.3};
  blue.diffuse = {0.5, 0.5, 0.5};
  blue.specular = {0.1, 0.2, 1.0};
  Light red = blue;
  red.direction = {-0.4, 0.8, 0.5};
  red.diffuse = {0.9, 0.1, 0.1};
  v.lighting.lights = {head, blue, red};
  v.lighting.ambient = {0.6, 0.8, 1.0};
}
void positionalLights(View& v) {
  const glm::dvec3 eye = v.camera.position, centre = v.camera.focalPoint;
  Light spot;
  spot.kind = LightKind::Positional;
  spot.position = eye + 0.3 * (centre - eye) + glm::dvec3(20.0, 10.0, 0.0);
  spot.direction = centre - spot.position;
  spot.coneAngle = 12.0;
  spot.exponent = 2.0;
  spot.attenuation = {0.5, 0.002, 1e-5};
  spot.specular = {0.3, 0.3, 1.0};
  Light point = spot;
  point.position = centre + glm::dvec3(0.0, 300.0, 100.0);
  point.coneAngle = 90.0;
  point.diffuse = {1.0, 0.8, 0.5};
  v.lighting.lights = {spot, point};
}
void oneSided(View& v) {
  v.lighting.twoSided = false;
  Light side;
  side.kind = LightKind::Directional;
  side.direction = {0.2, 1.0, -0.4};
  v.lighting.lights.push_back(side);
}

std::vector<AccuracyCase> cases() {
  auto ml = [] { return testing::fixture("marschner-lobb", {41, 41, 41}, volume::VoxelType::Float32); };
  auto mlBand = [] { return testing::bandTF(0.45, 0.6); };
  auto xray = [] { return testing::xrayRampTF(-1000, 3000); };
  auto gradOp = [] {
    transfer::TransferFunction tf = testing::softTissueTF();
    tf.gradientOpacity = {{0, 0.0}, {50, 0.3}, {200, 1.0}};
    return tf;
  };
  auto airTF = [] {
    transfer::TransferFunction tf;
    tf.color = {{-1024, {0.8, 0.9, 1.0}}, {500, {1, 1, 1}}};
    tf.opacity = {{-1024, 0.9}, {500, 0.1}};
    return tf;
  };
  auto isoTF = [] {
    transfer::TransferFunction tf;
    tf.color = {{-1024, {0.9, 0.7, 0.6}}, {0, {0.9, 0.7, 0.6}}, {300, {1, 1, 0.9}}, {3071, {1, 1, 1}}};
    tf.opacity = {{-1024, 0.3}, {3071, 1.0}};
    return tf;
  };
  auto iso = [](Appearance& a) { a.isoValues = {400, -500, 1200}; };
  auto softRange = [](Appearance& a) { a.averageRange = {-200, 3000}; };
  const BlendMode C = BlendMode::Composite;
  return {
      // Measured (96x96, dt = half the smallest spacing): head cases rmse ~1e-6..3e-6, max <= 3e-4;
      // Marschner-Lobb (float data, 4096 table bins) rmse ~1e-4, max ~7e-3. Bounds leave ~10x room.
      {"head_bone_shaded", testing::ctHead, testing::boneTF, true, C, false, 3e-5, 3e-3},
      {"head_bone_unshaded", testing::ctHead, testing::boneTF, false, C, true, 3e-5, 3e-3},
      {"head_soft_shaded", testing::ctHead, testing::softTissueTF, true, C, true, 3e-5, 3e-3},
      {"head_xray_shaded", testing::ctHead, xray, true, C, false, 3e-5, 3e-3},
      {"head_gradient_opacity", testing::ctHead, gradOp, true, C, false, 3e-5, 3e-3},
      {"head_mip", testing::ctHead, testing::boneTF, false, BlendMode::Maximum, true, 3e-5, 3e-3},
      {"head_minip", testing::ctHead, airTF, false, BlendMode::Minimum, false, 3e-5, 3e-3},
      {"head_average", testing::ctHead, xray, false, BlendMode::Average, true, 3e-5, 3e-3},
      {"head_average_range", testing::ctHead, xray, false, BlendMode::Average, false, 3e-5, 3e-3, softRange},
      {"head_additive", testing::ctHead, xray, false, BlendMode::Additive, false, 3e-5, 3e-3},
      {"head_weighted_average", testing::ctHead, xray, false, BlendMode::OpacityWeightedAverage, true, 3e-5, 3e-3},
      {"head_weighted_average_range", testing::ctHead, xray, false, BlendMode::OpacityWeightedAverage, false, 3e-5,
       3e-3, softRange},
      {"head_isosurface_shaded", testing::ctHead, isoTF, true, BlendMode::Isosurface, false, 3e-5, 3e-3, iso},
      {"head_isosurface_unshaded", testing::ctHead, isoTF, false, BlendMode::Isosurface, true, 3e-5, 3e-3, iso},
      {"head_bone_coloured_lights", testing::ctHead, testing::boneTF, true, C, false, 3e-5, 3e-3, nullptr, colouredLights},
      {"head_soft_positional_lights", testing::ctHead, testing::softTissueTF, true, C, false, 3e-5, 3e-3, nullptr,
       positionalLights},
      {"head_bone_one_sided", testing::ctHead, testing::boneTF, true, C, true, 3e-5, 3e-3, nullptr, oneSided},
      {"head_bone_no_lights", testing::ctHead, testing::boneTF, true, C, false, 3e-5, 3e-3, nullptr,
       [](View& v) { v.lighting.lights.clear(); }},
      {"head_isosurface_positional", testing::ctHead, isoTF, true, BlendMode::Isosurface, false, 3e-5, 3e-3, iso,
       positionalLights},
      {"ml_band_shaded", ml, mlBand, true, C, false, 1e-3, 0.03},
      {"ml_band_unshaded", ml, mlBand, false, C, true, 1e-3, 0.03},
  };
}

class Accuracy : public ::testing::TestWithParam<int> {};

TEST_P(Accuracy, EngineMatchesReference) {
  const AccuracyCase c = cases()[GetParam()];
  const auto vol = c.volume();
  const double dt = 0.5 * std::min({vol->geometry().spacing.x, vol->geometry().spacing.y, vol->geometry().spacing.z});
  Appearance a = appearance(c.shaded, dt);
  a.blend = c.blend;
  if (c.setup) c.setup(a);
  View view = orbitView(vol->geometry(), 35.0, 15.0, c.parallel, 96);
  if (c.lights) c.lights(view);
  Raycaster rc;
  rc.setVolume(vol);
  rc.setTransferFunction(c.tf());
  const Image engine = rc.render(a, view);
  if (c.lights) {
    // The lights must matter: the same scene under the headlight differs.
    View headlight = view;
    headlight.lighting = Lighting();
    EXPECT_GT(reference::rmse(engine, rc.render(a, headlight)), 1e-3) << c.name << ": the lights change nothing";
  }
  const Image ref = reference::renderReference(*vol, c.tf(), a, view);
  const reference::ImageError e = reference::compare(engine, ref);
  RecordProperty("rmse", std::to_string(e.rmse));
  RecordProperty("maxAbs", std::to_string(e.maxAbs));
  std::printf("[ accuracy ] %-24s %s\n", c.name.c_str(), reference::toString(e).c_str());
  double alpha = 0.0;
  for (std::size_t i = 3; i < ref.rgba.size(); i += 4) alpha += ref.rgba[i];
  ASSERT_GT(alpha, 10.0) << "scene renders (almost) nothing";
  EXPECT_LT(e.rmse, c.rmseBound) << c.name;
  EXPECT_LT(e.maxAbs, c.maxBound) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, Accuracy, ::testing::Range(0, int(cases().size())),
                         [](const auto& info) { return cases()[info.param].name; });

// Cropping by regions (VTK's fence, cross, their inversions and an arbitrary bit set): the engine
// takes exactly the samples the reference takes, in composite (shaded), MIP and isosurface, and each set removes
// part of the head that the sub-volume keeps and keeps part it removes.
TEST(Accuracy, CroppingRegionsMatchTheReference) {
  const auto vol = testing::ctHead();
  const glm::dvec3 d(vol->dims());
  const View base = orbitView(vol->geometry(), 35.0, 15.0, false, 96);
  for (const std::uint32_t regions : {kCropFence, kCropInvertedFence, kCropCross, kCropInvertedCross, 0x5a5a5a5u}) {
    for (const BlendMode blend : {BlendMode::Composite, BlendMode::Maximum, BlendMode::Isosurface}) {
      View view = base;
      view.crop.enabled = true;
      view.crop.min = 0.3 * d;
      view.crop.max = 0.7 * d;
      view.crop.regions = regions;
      Appearance a = appearance(blend == BlendMode::Composite, 0.5);
      a.blend = blend;
      a.isoValues = {-500, 400};
      transfer::TransferFunction tf = blend == BlendMode::Composite ? testing::boneTF() : testing::xrayRampTF(-1000, 3000);
      if (blend == BlendMode::Isosurface) tf.opacity = {{-1024, 0.4}, {3071, 1.0}};
      Raycaster rc;
      rc.setVolume(vol);
      rc.setTransferFunction(tf);
      const Image engine = rc.render(a, view);
      const Image ref = reference::renderReference(*vol, tf, a, view);
      const reference::ImageError e = reference::compare(engine, ref);
      char what[64];
      std::snprintf(what, sizeof what, "regions 0x%07x %s", regions, std::string(kBlendModeNames[int(blend)]).c_str());
      std::printf("[ accuracy ] %-32s %s\n", what, reference::toString(e).c_str());
      // Composite and MIP have packet forms with the region test; isosurface is scalar everywhere.
      EXPECT_EQ(rc.lastStats().isa,
                blend == BlendMode::Isosurface ? "scalar" : isaName(supportedIsas().back()))
          << what << ": the kernel that ran";
      EXPECT_LT(e.rmse, 3e-5) << what;
      EXPECT_LT(e.maxAbs, 3e-3) << what;
      View sub = view;
      sub.crop.regions = kCropSubVolume;
      EXPECT_GT(reference::rmse(engine, rc.render(a, sub)), 1e-3) << what << " differs from the sub-volume";
      ASSERT_GT(testing::totalAlpha(engine), 10.0) << what;
    }
  }
}

// Against the continuous Marschner-Lobb field: the reference at a very fine step stands in for the
// integral; the engine's error must shrink as its step shrinks.
TEST(Accuracy, ErrorShrinksWithSampleDistance) {
  const auto vol = testing::fixture("marschner-lobb", {41, 41, 41}, volume::VoxelType::Float32);
  const transfer::TransferFunction tf = testing::bandTF(0.3, 0.7);
  const View view = orbitView(vol->geometry(), 20.0, 30.0, true, 64);
  Appearance fine = appearance(false, 0.02);
  fine.terminationThreshold = 1.0;
  const Image truth = reference::renderReference(*vol, tf, fine, view);
  Raycaster rc;
  rc.setVolume(vol);
  rc.setTransferFunction(tf);
  double previous = 1e9;
  for (double dt : {2.0, 1.0, 0.5, 0.25}) {
    Appearance a = fine;
    a.sampleDistance = dt;
    const double err = reference::rmse(rc.render(a, view), truth);
    std::printf("[ accuracy ] dt %.3f rmse vs fine reference %.5f\n", dt, err);
    EXPECT_LT(err, previous) << "dt " << dt;
    previous = err;
  }
  EXPECT_LT(previous, 0.01);
}

// A transfer-function change re-classifies: the image after the change equals a fresh engine's image
// with the new function (so stale cell-cache bits or brick flags cannot survive), and the bricks are
// not rebuilt.
TEST(Reclassification, InvalidatesExactlyWhatItMust) {
  const auto vol = testing::ctHead();
  const View view = orbitView(vol->geometry(), 10.0, 10.0, false, 80);
  const Appearance a = appearance(true, 0.8);
  EngineOptions o;
  o.threads = 2;
  Raycaster rc(o);
  rc.setVolume(vol);
  const double brickingMs = rc.lastBrickingMs();
  const std::size_t brickBytes = rc.memory().brickBytes;
  rc.setTransferFunction(testing::boneTF());
  rc.render(a, view);  // fills the cell cache with cells invisible under the bone preset
  ASSERT_GT(rc.lastStats().counters.cellsMarkedInvisible, 0u);
  rc.setTransferFunction(testing::softTissueTF());  // those cells are visible now
  const Image changed = rc.render(a, view);
  Raycaster fresh(o);
  fresh.setVolume(vol);
  fresh.setTransferFunction(testing::softTissueTF());
  EXPECT_TRUE(reference::identical(changed, fresh.render(a, view)));
  EXPECT_EQ(rc.lastBrickingMs(), brickingMs) << "a transfer-function change must not rebrick";
  EXPECT_EQ(rc.memory().brickBytes, brickBytes);
  EXPECT_LT(rc.lastClassificationMs(), 50.0);
  // A second frame with an unchanged function reuses the cache: fewer cells newly marked.
  rc.render(a, view);
  EXPECT_EQ(rc.lastStats().counters.cellsMarkedInvisible, 0u) << "the cell cache must persist across frames";
}

}  // namespace
}  // namespace tessera::render

namespace tessera::render {
namespace {

// Interactive frames: subsample k renders a (w/k) x (h/k) grid of rays through the same camera and
// upsamples it. Fewer rays, close to the full image, and the full image again at k = 1.
TEST(Subsampling, RendersFewerRaysCloseToTheFullImage) {
  const auto vol = testing::ctHead();
  const View view = orbitView(vol->geometry(), -20.0, 10.0, false, 96);
  const Appearance a = appearance(true, 0.8);
  EngineOptions o;
  o.threads = 2;
  Raycaster rc(o);
  rc.setVolume(vol);
  rc.setTransferFunction(testing::boneTF());
  const Image full = rc.render(a, view);
  const std::uint64_t fullRays = rc.lastStats().counters.rays;
  for (int k : {2, 4}) {
    o.subsample = k;
    rc.setOptions(o);
    const Image sub = rc.render(a, view);
    ASSERT_EQ(sub.width, full.width);
    ASSERT_EQ(sub.height, full.height);
    EXPECT_EQ(rc.lastStats().subsample, k);
    EXPECT_LE(rc.lastStats().counters.rays, fullRays / (k * k) + 2 * 96 / k + 1);
    const double err = reference::rmse(sub, full);
    std::printf("[ accuracy ] subsample %d: rmse vs full %.4f\n", k, err);
    EXPECT_LT(err, k == 2 ? 0.08 : 0.12);  // measured 0.061 and 0.078 on this 96 x 96 view
  }
  o.subsample = 1;
  rc.setOptions(o);
  EXPECT_TRUE(reference::identical(rc.render(a, view), full));
}

}  // namespace
}  // namespace tessera::render
