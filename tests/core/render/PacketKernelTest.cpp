// SPDX-License-Identifier: MIT
// The packet kernels (AVX2, AVX-512) against the scalar kernel: bit-identical images and depths for
// every voxel type, blend mode, shading, gradient opacity, projection, thread count, brick size and
// acceleration switch, on every path this CPU supports. Also: which path ran is reported, cells are
// still marked invisible and the cache persists, and TESSERA_ISA / EngineOptions::isa select a path.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "core/render/Isa.h"
#include "core/render/Raycaster.h"
#include "core/util/Error.h"
#include "tests/reference/ImageMetrics.h"
#include "tests/support/EngineChecks.h"
#include "tests/support/TestScenes.h"

namespace tessera::render {
namespace {

using testing::appearance;
using testing::orbitView;

std::vector<Isa> vectorIsas() {
  std::vector<Isa> out = supportedIsas();
  out.erase(out.begin());  // the scalar kernel is what they are compared with
  return out;
}

struct Case {
  std::string name;
  std::function<std::shared_ptr<const volume::Volume>()> volume;
  std::function<transfer::TransferFunction()> tf;
  bool shaded;
  double dt;
  bool jitter = false;  // Appearance::jitter
};

transfer::TransferFunction withGradientOpacity(transfer::TransferFunction tf, double top) {
  tf.gradientOpacity = {{0.0, 0.0}, {0.3 * top, 0.6}, {top, 1.0}};
  return tf;
}

// Int16 over nearly its whole range, so no 16-bit packed gradient holds its differences.
std::shared_ptr<const volume::Volume> wideRangeSphere() {
  auto v = std::make_shared<volume::Volume>(*testing::fixture("sphere", {34, 31, 38}, volume::VoxelType::Int16));
  const double scale = volume::fixtureValueScale(volume::VoxelType::Int16);
  const glm::ivec3 d = v->dims();
  for (int k = 0; k < d.z; ++k)
    for (int j = 0; j < d.y; ++j)
      for (int i = 0; i < d.x; ++i) v->setValue(i, j, k, std::round(v->value(i, j, k) / scale * 62000.0 - 31000.0));
  v->updateRange();
  return v;
}

std::vector<Case> cases() {
  return {
      {"head_bone_shaded", testing::ctHead, testing::boneTF, true, 0.7},
      {"head_soft_unshaded", testing::ctHead, testing::softTissueTF, false, 0.9},
      {"head_xray_shaded", testing::ctHead, [] { return testing::xrayRampTF(-1000, 3000); }, true, 1.3},
      {"head_soft_gradient_opacity", testing::ctHead, [] { return withGradientOpacity(testing::softTissueTF(), 200.0); },
       true, 1.1},
      {"ml_float_band_shaded",
       [] { return testing::fixture("marschner-lobb", {41, 41, 41}, volume::VoxelType::Float32); },
       [] { return testing::bandTF(0.45, 0.6); }, true, 0.37},
      {"sphere_u8_unshaded", [] { return testing::fixture("sphere", {30, 33, 35}, volume::VoxelType::UInt8); },
       [] { return testing::bandTF(60, 250); }, false, 0.5},
      {"sphere_u16_shaded", [] { return testing::fixture("sphere", {37, 29, 40}, volume::VoxelType::UInt16); },
       [] { return testing::bandTF(100, 2000); }, true, 0.6},
      // The other two gradient-grid forms (GradientGrid.h): 10-bit packed (8-bit voxels), and float for
      // 16-bit voxels whose range is wider than 32767; sizes that are no multiple of the brick or
      // sub-block, so sub-blocks at the volume's edge clamp their borders.
      {"sphere_u8_shaded", [] { return testing::fixture("sphere", {30, 33, 35}, volume::VoxelType::UInt8); },
       [] { return testing::bandTF(60, 250); }, true, 0.5},
      {"sphere_i16_wide_range_shaded", wideRangeSphere, [] { return testing::bandTF(-20000, 25000); }, true, 0.6},
      {"head_bone_shaded_jittered", testing::ctHead, testing::boneTF, true, 0.7, true},
  };
}

Image render(const Case& c, const View& view, EngineOptions o, BlendMode blend = BlendMode::Composite,
             std::string* ran = nullptr, Interpolation interpolation = Interpolation::Linear) {
  Raycaster rc(o);
  rc.setVolume(c.volume());
  rc.setTransferFunction(c.tf());
  Appearance a = appearance(c.shaded, c.dt);
  a.blend = blend;
  a.interpolation = interpolation;
  a.jitter = c.jitter;
  Image img = rc.render(a, view);
  if (ran) *ran = rc.lastStats().isa;
  return img;
}

using testing::expectIdentical;

// One frame of the case's volume and transfer function on `isa` (2 threads); `ran` gets the path used.
Image renderOn(Isa isa, const Case& c, const std::shared_ptr<const volume::Volume>& vol, const Appearance& a,
               const View& view, std::string* ran = nullptr) {
  EngineOptions o;
  o.threads = 2;
  o.isa = isa;
  Raycaster rc(o);
  rc.setVolume(vol);
  rc.setTransferFunction(c.tf());
  Image img = rc.render(a, view);
  if (ran) *ran = rc.lastStats().isa;
  return img;
}

class PacketKernel : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(PacketKernel, EveryPathGivesTheScalarImage) {
  const auto [index, parallel] = GetParam();
  const Case c = cases()[index];
  const View view = orbitView(c.volume()->geometry(), 35.0, 25.0, parallel, 88);
  for (Interpolation in : {Interpolation::Linear, Interpolation::Nearest})
    for (BlendMode m : {BlendMode::Composite, BlendMode::Maximum, BlendMode::Minimum, BlendMode::Additive}) {
      EngineOptions scalar;
      scalar.threads = 2;
      scalar.isa = Isa::Scalar;
      std::string ran;
      const Image ref = render(c, view, scalar, m, &ran, in);
      EXPECT_EQ(ran, "scalar");
      for (Isa isa : vectorIsas()) {
        EngineOptions o = scalar;
        o.isa = isa;
        const std::string what = c.name + " " + isaName(isa) + " blend " + std::to_string(int(m)) +
                                 (in == Interpolation::Nearest ? " nearest" : " linear");
        expectIdentical(ref, render(c, view, o, m, &ran, in), what);
        EXPECT_EQ(ran, isaName(isa));
        o.entryPoints = o.cellCache = o.brickSkipping = o.gradientCache = false;
        expectIdentical(ref, render(c, view, o, m, nullptr, in), what + " without accelerations");
      }
    }
}

TEST_P(PacketKernel, ThreadCountsAndBrickSizesOnEveryPath) {
  const auto [index, parallel] = GetParam();
  const Case c = cases()[index];
  const View view = orbitView(c.volume()->geometry(), -120.0, -40.0, parallel, 72);
  EngineOptions scalar;
  scalar.threads = 1;
  scalar.isa = Isa::Scalar;
  const Image ref = render(c, view, scalar);
  for (Isa isa : vectorIsas()) {
    for (int threads : {1, 2, 7}) {
      EngineOptions o = scalar;
      o.isa = isa;
      o.threads = threads;
      expectIdentical(ref, render(c, view, o), c.name + " " + isaName(isa) + " threads " + std::to_string(threads));
    }
    for (int brick : {8, 16, 64}) {
      EngineOptions o = scalar;
      o.isa = isa;
      o.threads = 2;
      o.brickSize = brick;
      expectIdentical(ref, render(c, view, o), c.name + " " + isaName(isa) + " brick " + std::to_string(brick));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, PacketKernel, ::testing::Combine(::testing::Range(0, 10), ::testing::Bool()),
                         [](const auto& info) {
                           return cases()[std::get<0>(info.param)].name +
                                  (std::get<1>(info.param) ? "_parallel" : "_perspective");
                         });

// Early termination and the camera inside the volume (rays starting mid-brick) on every path.
TEST(PacketKernel, TerminationThresholdsAndCameraInside) {
  const Case c = cases()[0];
  const auto vol = c.volume();
  View view = orbitView(vol->geometry(), 0.0, 0.0, false, 64);
  view.camera.position = vol->geometry().centre() + glm::dvec3(0, -30, 10);
  view.camera.viewAngle = 90.0;
  for (double threshold : {0.5, 0.99, 1.0}) {
    Appearance a = appearance(true, 0.8);
    a.terminationThreshold = threshold;
    const Image ref = renderOn(Isa::Scalar, c, vol, a, view);
    for (Isa isa : vectorIsas())
      expectIdentical(ref, renderOn(isa, c, vol, a, view), std::string(isaName(isa)) + " threshold " + std::to_string(threshold));
  }
}

// Lights (RenderContract.h: the light model): every kind runs the packet kernels and gives the scalar
// image bit for bit - a grey directional light off the view axis, dimmed, lighting one side only;
// coloured, several (a light kit's warm key, cool fill, back light and headlight), positional with
// attenuation, spots with their cones, a tinted ambient light, and the ambient term alone.
TEST(PacketKernel, LightsOnEveryPath) {
  const Case c = cases()[0];
  const auto vol = c.volume();
  Light side;
  side.kind = LightKind::Directional;
  side.direction = {0.3, -1.0, 0.4};
  side.diffuse = side.specular = glm::dvec3(0.7);
  Light blue = side;
  blue.specular = {0.2, 0.2, 1.0};
  Light point;
  point.kind = LightKind::Positional;
  point.position = vol->geometry().centre() + glm::dvec3(0.0, 200.0, 0.0);
  Light near = point;  // close to the volume, attenuated with distance
  near.position = vol->geometry().centre() + glm::dvec3(10.0, -40.0, 20.0);
  near.attenuation = {0.5, 0.01, 0.0005};
  near.diffuse = {1.0, 0.8, 0.6};
  Light spot = point;  // a narrow cone on part of the volume
  spot.position = vol->geometry().centre() + glm::dvec3(0.0, -120.0, 0.0);
  spot.direction = {0.0, 1.0, 0.05};
  spot.coneAngle = 12.0;
  spot.exponent = 3.0;
  Light key = side, fill = side, back = side;
  key.diffuse = key.specular = {1.0, 0.93, 0.8};
  fill.direction = {-0.6, -0.2, -0.3};
  fill.diffuse = {0.25, 0.3, 0.4};
  fill.specular = glm::dvec3(0.0);
  back.direction = {0.1, 1.0, -0.5};
  back.diffuse = back.specular = {0.3, 0.3, 0.35};
  struct LightCase {
    std::string name;
    Lighting lighting;
  };
  Lighting oneSided;
  oneSided.twoSided = false;
  std::vector<LightCase> lightCases = {{"side", {{side}, glm::dvec3(0.5), true}},
                                       {"headlight_one_sided", oneSided},
                                       {"blue_specular", {{blue}, glm::dvec3(1.0), true}},
                                       {"two_lights", {{side, Light()}, glm::dvec3(1.0), true}},
                                       {"point", {{point}, glm::dvec3(1.0), true}},
                                       {"near_attenuated", {{near}, glm::dvec3(0.3), true}},
                                       {"spot_and_headlight", {{spot, Light()}, glm::dvec3(0.2), false}},
                                       {"light_kit", {{key, fill, back, Light()}, glm::dvec3(1.0), true}},
                                       {"ambient_only", {{}, glm::dvec3(0.8, 0.9, 1.0), true}},
                                       {"tinted_ambient", {{side}, glm::dvec3(1.0, 0.5, 0.5), true}}};
  for (bool parallel : {false, true}) {
    std::vector<Image> images;
    for (const LightCase& lc : lightCases) {
      View view = orbitView(vol->geometry(), 35.0, 25.0, parallel, 64);
      view.lighting = lc.lighting;
      const Appearance a = appearance(true, c.dt);
      const Image ref = renderOn(Isa::Scalar, c, vol, a, view);
      for (Isa isa : vectorIsas()) {
        const std::string what = lc.name + (parallel ? " parallel " : " perspective ") + isaName(isa);
        std::string ran;
        expectIdentical(ref, renderOn(isa, c, vol, a, view, &ran), what);
        EXPECT_EQ(ran, isaName(isa)) << what;
      }
      for (std::size_t k = 0; k < images.size(); ++k)  // every case lights the volume its own way
        EXPECT_GT(reference::rmse(ref, images[k]), 1e-3) << lc.name << " vs " << lightCases[k].name;
      images.push_back(ref);
    }
  }
}

// The packet path uses the cell invisibility cache as the scalar one does: cells are marked in the
// first frame and the second frame of the same transfer function marks none.
TEST(PacketKernel, CellCacheIsFilledAndPersists) {
  for (Isa isa : vectorIsas()) {
    const Case c = cases()[1];
    EngineOptions o;
    o.threads = 2;
    o.isa = isa;
    Raycaster rc(o);
    rc.setVolume(c.volume());
    rc.setTransferFunction(c.tf());
    const View view = orbitView(c.volume()->geometry(), 10.0, 10.0, true, 64);
    const Appearance a = appearance(false, 1.0);
    rc.render(a, view);
    EXPECT_GT(rc.lastStats().counters.cellsMarkedInvisible, 0u) << isaName(isa);
    rc.render(a, view);
    EXPECT_EQ(rc.lastStats().counters.cellsMarkedInvisible, 0u) << isaName(isa);
    EXPECT_GT(rc.lastStats().counters.skippedByCellCache, 0u) << isaName(isa);
  }
}

TEST(PacketKernel, IsaSelection) {
  EXPECT_TRUE(isaSupported(Isa::Scalar));
  EXPECT_EQ(parseIsa("avx2", "test"), Isa::Avx2);
  EXPECT_THROW(parseIsa("neon", "test"), util::Error);
  ::setenv("TESSERA_ISA", "scalar", 1);
  EXPECT_EQ(resolveIsa(Isa::Auto), Isa::Scalar);
  EXPECT_EQ(resolveIsa(Isa::Scalar), Isa::Scalar);  // explicit options win over the environment
  ::setenv("TESSERA_ISA", "sse9", 1);
  EXPECT_THROW(resolveIsa(Isa::Auto), util::Error);
  ::unsetenv("TESSERA_ISA");
  EXPECT_EQ(resolveIsa(Isa::Auto), bestIsa());
  // A path the CPU lacks is refused where the options are committed, not silently replaced.
  for (Isa i : {Isa::Avx2, Isa::Avx512})
    if (!isaSupported(i)) {
      EngineOptions o;
      o.isa = i;
      EXPECT_THROW(o.validate(), util::Error);
    }
  // Nearest interpolation runs the packet kernels; average blending runs the scalar kernel, and says so.
  const Case c = cases()[5];
  EngineOptions o;
  o.threads = 1;
  Raycaster rc(o);
  rc.setVolume(c.volume());
  rc.setTransferFunction(c.tf());
  Appearance a = appearance(false, 0.5);
  a.interpolation = Interpolation::Nearest;
  rc.render(a, orbitView(c.volume()->geometry(), 0, 0, true, 16));
  EXPECT_EQ(rc.lastStats().isa, isaName(resolveIsa(Isa::Auto)));
  a.blend = BlendMode::Average;
  rc.render(a, orbitView(c.volume()->geometry(), 0, 0, true, 16));
  EXPECT_EQ(rc.lastStats().isa, "scalar");
}

}  // namespace
}  // namespace tessera::render

namespace tessera::render {
namespace {

// One engine reused across sample distances (the table's step correction changes per frame), with
// termination only at saturation: every path equals the scalar one frame by frame (a packet kernel
// that left its brick's queues filled replayed stale rays in the next frame).
TEST(PacketKernel, ReusedEngineAcrossSampleDistances) {
  const auto vol = testing::fixture("marschner-lobb", {41, 41, 41}, volume::VoxelType::Float32);
  const transfer::TransferFunction tf = testing::bandTF(0.3, 0.7);
  const View view = orbitView(vol->geometry(), 20.0, 30.0, true, 64);
  for (Isa isa : vectorIsas()) {
    EngineOptions so, vo;
    so.isa = Isa::Scalar;
    vo.isa = isa;
    Raycaster rs(so), rv(vo);
    rs.setVolume(vol);
    rv.setVolume(vol);
    rs.setTransferFunction(tf);
    rv.setTransferFunction(tf);
    for (double dt : {2.0, 1.0, 0.5, 0.25}) {
      Appearance a = appearance(false, dt);
      a.terminationThreshold = 1.0;
      expectIdentical(rs.render(a, view), rv.render(a, view), std::string(isaName(isa)) + " dt " + std::to_string(dt));
    }
  }
}

}  // namespace
}  // namespace tessera::render
