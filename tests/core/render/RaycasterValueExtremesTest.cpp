// SPDX-License-Identifier: MIT
// Extreme values and transfer functions, each against the reference renderer and for exactness
// (EngineChecks.h), in every blend mode where the case has one: int16 and uint16 at both ends of their
// range, a single bright voxel (in a brick's middle, on a brick corner, on the volume's corner),
// opacity 1 at a single value, opacity 1e-7 over 4 m of ray (accumulation precision), all-transparent
// (no sample is taken) and all-opaque (one sample per ray) transfer functions, shading that would
// overshoot 1 (clamped), termination thresholds from a millionth to 1, and what is refused.
#include <gtest/gtest.h>

#include <cmath>

#include "core/render/Raycaster.h"
#include "core/util/Error.h"
#include "tests/reference/ImageMetrics.h"
#include "tests/reference/ReferenceRenderer.h"
#include "tests/support/EngineChecks.h"
#include "tests/support/TestScenes.h"

namespace tessera::render {
namespace {

using testing::checkAgainstReference;
using testing::EngineCase;
using testing::totalAlpha;

constexpr BlendMode kBlendModes[] = {BlendMode::Composite, BlendMode::Maximum, BlendMode::Minimum,
                                     BlendMode::Average};

std::string blendName(BlendMode m) {
  const char* names[] = {"composite", "maximum", "minimum", "average"};
  return names[int(m)];
}

// A 20^3 volume of `type` whose values sweep the type's whole range, with the extremes themselves in
// whole slabs (first and last 3 slices), coloured and ramped over the whole range.
EngineCase fullRange(volume::VoxelType type, double lo, double hi) {
  EngineCase e = testing::sphereCase({20, 20, 20}, glm::dvec3(1.0), type);
  volume::Volume& v = *e.volume;
  const glm::ivec3 d = v.geometry().dims;
  for (int k = 0; k < d.z; ++k)
    for (int j = 0; j < d.y; ++j)
      for (int i = 0; i < d.x; ++i) {
        const double t = (i * 7 + j * 13 + k * 29) % 101 / 100.0;
        v.setValue(i, j, k, k < 3 ? lo : k >= d.z - 3 ? hi : lo + t * (hi - lo));
      }
  v.updateRange();
  e.tf.color = {{lo, {0.1, 0.3, 1.0}}, {hi, {1.0, 0.6, 0.1}}};
  e.tf.opacity = {{lo, 0.02}, {hi, 0.6}};
  return e;
}

TEST(ValueExtremes, Int16AndUInt16AtBothEndsOfTheirRange) {
  for (BlendMode m : kBlendModes) {
    for (auto [type, lo, hi] : {std::tuple{volume::VoxelType::Int16, -32768.0, 32767.0},
                                std::tuple{volume::VoxelType::UInt16, 0.0, 65535.0}}) {
      EngineCase e = fullRange(type, lo, hi);
      e.appearance.blend = m;
      const std::string what = std::string(type == volume::VoxelType::Int16 ? "int16" : "uint16") + ", " + blendName(m);
      const Image im = checkAgainstReference(e, what);
      EXPECT_GT(totalAlpha(im), 10.0) << what;
    }
  }
}

TEST(ValueExtremes, SingleBrightVoxel) {
  // One voxel of 4095 in zeros; visible only above 2000, so every brick but its neighbours is skipped.
  // On a brick corner it lies in the cells of eight bricks, on the volume's corner in one cell only.
  for (const glm::ivec3 at : {glm::ivec3(13, 11, 14), glm::ivec3(8, 8, 8), glm::ivec3(0, 0, 0)}) {
    for (BlendMode m : kBlendModes) {
      EngineCase e = testing::sphereCase({33, 33, 33}, glm::dvec3(1.0), volume::VoxelType::Int16);
      volume::Volume& v = *e.volume;
      std::fill(v.bytes(), v.bytes() + v.byteSize(), std::byte{0});
      v.setValue(at.x, at.y, at.z, 4095);
      v.updateRange();
      e.tf.color = {{0, {1, 1, 1}}};
      e.tf.opacity = {{0, 0.0}, {2000, 0.0}, {4095, 1.0}};
      if (m == BlendMode::Minimum) e.tf.opacity = {{0, 0.0}, {1, 0.5}, {4095, 1.0}};  // near the voxel only
      e.appearance.blend = m;
      e.view = testing::orbitView(v.geometry(), 35.0, 25.0, true, 33, 1.0);
      e.view.camera.focalPoint = glm::dvec3(at);
      e.view.camera.position = glm::dvec3(at) - glm::dvec3(60, 80, 50);  // into the box at its corner
      e.view.camera.parallelScale = 3.0;  // 33 pixels over 6 mm: the voxel's neighbourhood
      const std::string what = "voxel at " + std::to_string(at.x) + "," + std::to_string(at.y) + "," +
                               std::to_string(at.z) + ", " + blendName(m);
      const Image im = checkAgainstReference(e, what, 3e-3, 0.06);
      if (m == BlendMode::Composite || m == BlendMode::Maximum) {  // the mean along a ray stays dark
        EXPECT_GT(im.pixel(16, 16)[3], 0.05f) << what << ": the voxel shows";
      }
      EXPECT_EQ(im.pixel(0, 0)[3], 0.0f) << what << ": nothing but the voxel shows";
    }
  }
}

TEST(TransferExtremes, OpacityOneAtASingleValue) {
  // A spike: opacity 1 at 2048 only, 0 one value either side. Sampled one entry per integer value,
  // the engine's table holds the same piecewise-linear function as the reference evaluates.
  for (BlendMode m : kBlendModes) {
    EngineCase e = testing::sphereCase({33, 31, 29}, glm::dvec3(1.0), volume::VoxelType::Int16);
    e.tf.opacity = {{2047, 0.0}, {2048, 1.0}, {2049, 0.0}};
    e.appearance.blend = m;
    e.appearance.sampleDistance = 0.25;
    // The bounds of a discontinuous function (RandomScenesTest): the engine interpolates step-corrected
    // opacities between its table's entries, the reference corrects the interpolated opacity, and on
    // the spike's flanks 1 - (1 - a)^(dt / unit) is far from linear (0.5 at mid-flank against 0.16).
    const Image im = checkAgainstReference(e, "spike, " + blendName(m), 1e-2, 0.5);
    if (m == BlendMode::Composite) {
      EXPECT_GT(totalAlpha(im), 1.0) << "the spike's iso-surface shows";
    }
  }
}

TEST(TransferExtremes, TinyOpacityOverFourMetresOfRay) {
  // 1e-7 per mm through a 4096 mm needle in 0.5 mm steps: 8191 samples of 5e-8 each. Exact alpha
  // 1 - (1 - 1e-7)^4095 = 4.094e-4; float accumulation must keep it to a thousandth of itself.
  auto vol = testing::fixture("constant", {2, 2, 4097}, volume::VoxelType::Float32);
  transfer::TransferFunction tf;
  tf.color = {{0.0, {0.5, 0.25, 1.0}}};
  tf.opacity = {{0.0, 1e-7}};
  Appearance a = testing::appearance(false, 0.5);
  a.terminationThreshold = 1.0;
  const View view = testing::parallelAlongZ(vol->geometry().centre(), 3000.0, 3, 0.4);
  const double exact = 1.0 - std::pow(1.0 - 1e-7, 4096.0);
  const Image im = testing::renderEngine(vol, tf, a, view);
  const Image ref = reference::renderReference(*vol, tf, a, view, 1);
  for (const Image* i : {&im, &ref}) {
    const float* p = i->pixel(1, 1);
    EXPECT_NEAR(p[3], exact, 1e-3 * exact) << (i == &im ? "engine" : "reference");
    EXPECT_NEAR(p[2], exact, 1e-3 * exact) << "premultiplied blue";
    EXPECT_NEAR(p[1], 0.25 * exact, 1e-3 * exact) << "premultiplied green";
  }
}

TEST(TransferExtremes, AllTransparentTakesNoSample) {
  auto head = testing::ctHead();
  transfer::TransferFunction clear = testing::boneTF();
  for (auto& p : clear.opacity) p.alpha = 0.0;
  const Appearance a = testing::appearance(true, 0.5);
  const View view = testing::orbitView(head->geometry(), 30.0, 10.0, false, 128);
  Raycaster r;
  r.setVolume(head);
  r.setTransferFunction(clear);
  const Image im = r.render(a, view);
  EXPECT_EQ(totalAlpha(im), 0.0);
  const FrameCounters& c = r.lastStats().counters;
  EXPECT_EQ(c.samples, 0u) << "an all-transparent transfer function reconstructs nothing";
  EXPECT_EQ(c.gradientsComputed, 0u);
  EXPECT_EQ(c.brickVisits, 0u);
  const double clearMs = r.lastStats().timings.totalMs;
  r.setTransferFunction(testing::boneTF());
  r.render(a, view);
  ::testing::Test::RecordProperty("all_transparent_ms", std::to_string(clearMs));
  ::testing::Test::RecordProperty("bone_ms", std::to_string(r.lastStats().timings.totalMs));
  EXPECT_GT(r.lastStats().counters.samples, 10000u);
}

TEST(TransferExtremes, AllOpaqueStopsAtTheFirstSample) {
  EngineCase e = testing::sphereCase({32, 32, 32}, glm::dvec3(1.0), volume::VoxelType::Int16);
  e.tf.opacity = {{0, 1.0}};
  const Image im = checkAgainstReference(e, "all opaque");
  Raycaster r(testing::checkOptions());
  r.setVolume(e.volume);
  r.setTransferFunction(e.tf);
  r.render(e.appearance, e.view);
  const FrameCounters& c = r.lastStats().counters;
  EXPECT_GT(c.rays, 500u);
  EXPECT_EQ(c.samples, c.rays) << "each ray stops at its first sample";
  EXPECT_EQ(c.raysTerminatedEarly, c.rays);
  for (std::size_t i = 3; i < im.rgba.size(); i += 4) {
    if (im.rgba[i] > 0.0f) {
      EXPECT_EQ(im.rgba[i], 1.0f);
    }
  }
}

TEST(TransferExtremes, ShadingThatWouldOvershootIsClamped) {
  // ka + kd = 1.5 and a specular of 1 on white: unclamped colours reach 2.5. Premultiplied, no channel
  // may exceed its pixel's alpha.
  for (BlendMode m : {BlendMode::Composite, BlendMode::Maximum}) {
    EngineCase e = testing::sphereCase({30, 30, 30}, glm::dvec3(1.0));
    e.tf.color = {{0, {1, 1, 1}}};
    e.appearance.shading = {true, 0.5, 1.0, 1.0, 4.0};
    e.appearance.blend = m;
    const Image im = checkAgainstReference(e, "overshooting shading, " + blendName(m));
    for (std::size_t p = 0; p < im.rgba.size(); p += 4)
      for (int ch = 0; ch < 3; ++ch) EXPECT_LE(im.rgba[p + ch], im.rgba[p + 3] + 1e-6f);
  }
}

TEST(TransferExtremes, ColourOrOpacityOutsideTheUnitRangeIsRefused) {
  // Out-of-range or NaN control points are an error naming the point, not silently clamped.
  Raycaster r;
  transfer::TransferFunction tf = testing::boneTF();
  tf.color[1].rgb[0] = 1.5;
  EXPECT_THROW(r.setTransferFunction(tf), util::Error);
  tf = testing::boneTF();
  tf.opacity[0].alpha = std::nan("");
  EXPECT_THROW(r.setTransferFunction(tf), util::Error);
  tf = testing::boneTF();
  tf.opacity[0].alpha = -1e-9;
  try {
    r.setTransferFunction(tf);
    ADD_FAILURE() << "a negative opacity was accepted";
  } catch (const util::Error& err) {
    EXPECT_NE(std::string(err.what()).find("opacity[0]"), std::string::npos) << err.what();
  }
}

TEST(TransferExtremes, TerminationThresholdsFromAMillionthToOne) {
  // 1e-6: each ray stops after its first visible sample; 1: only when saturated. Zero is refused (a
  // ray would stop before it starts). Every blend mode (termination applies to composite only).
  for (double threshold : {1e-6, 0.01, 0.5, 0.99, 1.0}) {
    for (BlendMode m : kBlendModes) {
      EngineCase e = testing::sphereCase({28, 30, 26}, glm::dvec3(1.0), volume::VoxelType::Int16);
      e.tf = testing::xrayRampTF(0, 4095);
      e.tf.opacity.back().alpha = 0.4;
      e.appearance.terminationThreshold = threshold;
      e.appearance.blend = m;
      const std::string what = "threshold " + std::to_string(threshold) + ", " + blendName(m);
      const Image im = checkAgainstReference(e, what, 2e-3, 0.06);
      if (m != BlendMode::Minimum) {  // the minimum along every ray is the empty outside
        EXPECT_GT(totalAlpha(im), 1.0) << what;
      }
    }
  }
  EngineCase e = testing::sphereCase({8, 8, 8}, glm::dvec3(1.0));
  e.appearance.terminationThreshold = 0.0;
  EXPECT_THROW(testing::renderEngine(e), util::Error);
}

}  // namespace
}  // namespace tessera::render
