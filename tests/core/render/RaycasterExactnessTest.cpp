// SPDX-License-Identifier: MIT
// Every acceleration on vs off, thread counts and brick sizes give the same image. The target is
// bit-identical (skips change where work starts, never the arithmetic of a sample), and these tests
// assert exactly that: any difference at all fails.
#include <gtest/gtest.h>

#include <functional>

#include "core/render/Raycaster.h"
#include "tests/reference/ImageMetrics.h"
#include "tests/support/EngineChecks.h"
#include "tests/support/TestScenes.h"

namespace tessera::render {
namespace {

using testing::appearance;
using testing::orbitView;

struct Scene {
  std::string name;
  std::function<std::shared_ptr<const volume::Volume>()> volume;
  std::function<transfer::TransferFunction()> tf;
  bool shaded;
  double dt;
  bool jitter = false;  // Appearance::jitter: a per-pixel lattice offset, so skips meet other samples
};

std::vector<Scene> scenes() {
  return {
      {"head_bone_shaded", testing::ctHead, testing::boneTF, true, 0.7},
      {"head_soft_unshaded", testing::ctHead, testing::softTissueTF, false, 0.9},
      {"head_xray_shaded", testing::ctHead, [] { return testing::xrayRampTF(-1000, 3000); }, true, 1.3},
      {"ml_band_shaded", [] { return testing::fixture("marschner-lobb", {41, 41, 41}, volume::VoxelType::Float32); },
       [] { return testing::bandTF(0.45, 0.6); }, true, 0.37},
      {"sphere_u8_unshaded", [] { return testing::fixture("sphere", {30, 33, 35}, volume::VoxelType::UInt8); },
       [] { return testing::bandTF(60, 250); }, false, 0.5},
      // Opacity zero at the background value itself and rising from the next one: the background is
      // skipped (exact bins for integer voxels, constant cells), everything else sampled.
      {"sphere_u8_ramp_from_background", [] { return testing::fixture("sphere", {30, 33, 35}, volume::VoxelType::UInt8); },
       [] { return testing::xrayRampTF(0, 255); }, true, 0.6},
      {"head_bone_shaded_jittered", testing::ctHead, testing::boneTF, true, 0.7, true},
      {"sphere_u8_ramp_from_background_jittered",
       [] { return testing::fixture("sphere", {30, 33, 35}, volume::VoxelType::UInt8); },
       [] { return testing::xrayRampTF(0, 255); }, true, 0.6, true},
  };
}

Image renderWith(const Scene& s, const View& view, EngineOptions o, BlendMode blend = BlendMode::Composite,
                 double threshold = 0.99) {
  Raycaster rc(o);
  rc.setVolume(s.volume());
  rc.setTransferFunction(s.tf());
  Appearance a = appearance(s.shaded, s.dt);
  a.blend = blend;
  a.terminationThreshold = threshold;
  a.jitter = s.jitter;
  return rc.render(a, view);
}

using testing::expectIdentical;

// Every test below runs on every kernel path this CPU supports (scalar, AVX2, AVX-512).
std::vector<Isa> paths() { return supportedIsas(); }

class Exactness : public ::testing::TestWithParam<std::tuple<int, bool, Isa>> {};

TEST_P(Exactness, EachAccelerationOffGivesTheSameImage) {
  const auto [sceneIndex, parallel, isa] = GetParam();
  const Scene s = scenes()[sceneIndex];
  const View view = orbitView(s.volume()->geometry(), 30.0, 20.0, parallel, 96);
  EngineOptions on;
  on.threads = 2;
  on.brickSize = 16;
  on.isa = isa;
  const Image ref = renderWith(s, view, on);
  double alpha = 0.0;
  for (std::size_t i = 3; i < ref.rgba.size(); i += 4) alpha += ref.rgba[i];
  ASSERT_GT(alpha, 10.0) << "scene renders (almost) nothing: the test would prove little";
  const std::pair<const char*, bool EngineOptions::*> switches[] = {
      {"entryPoints", &EngineOptions::entryPoints},
      {"cellCache", &EngineOptions::cellCache},
      {"brickSkipping", &EngineOptions::brickSkipping},
      {"gradientCache", &EngineOptions::gradientCache}};
  for (const auto& [name, member] : switches) {
    EngineOptions off = on;
    off.*member = false;
    expectIdentical(ref, renderWith(s, view, off), s.name + " without " + name);
  }
  EngineOptions none = on;
  none.entryPoints = none.cellCache = none.brickSkipping = none.gradientCache = false;
  expectIdentical(ref, renderWith(s, view, none), s.name + " without any acceleration");
}

TEST_P(Exactness, EarlyTerminationAtThresholdOneIsExact) {
  const auto [sceneIndex, parallel, isa] = GetParam();
  const Scene s = scenes()[sceneIndex];
  const View view = orbitView(s.volume()->geometry(), -50.0, 10.0, parallel, 64);
  EngineOptions on;
  on.threads = 2;
  on.isa = isa;
  EngineOptions off = on;
  off.earlyTermination = false;
  expectIdentical(renderWith(s, view, on, BlendMode::Composite, 1.0), renderWith(s, view, off, BlendMode::Composite, 1.0),
                  s.name + " early termination at 1.0");
}

TEST_P(Exactness, BrickSizesGiveTheSameImage) {
  const auto [sceneIndex, parallel, isa] = GetParam();
  const Scene s = scenes()[sceneIndex];
  const View view = orbitView(s.volume()->geometry(), 100.0, -35.0, parallel, 64);
  EngineOptions o;
  o.threads = 2;
  o.brickSize = 32;
  o.isa = isa;
  const Image ref = renderWith(s, view, o);
  for (int b : {8, 16, 64}) {
    o.brickSize = b;
    expectIdentical(ref, renderWith(s, view, o), s.name + " brick size " + std::to_string(b));
  }
}

TEST_P(Exactness, ThreadCountsGiveBitIdenticalImages) {
  const auto [sceneIndex, parallel, isa] = GetParam();
  const Scene s = scenes()[sceneIndex];
  const View view = orbitView(s.volume()->geometry(), 200.0, 60.0, parallel, 80);
  EngineOptions o;
  o.threads = 1;
  o.isa = isa;
  const Image ref = renderWith(s, view, o);
  for (int t : {2, 7}) {
    o.threads = t;
    expectIdentical(ref, renderWith(s, view, o), s.name + " threads " + std::to_string(t));
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Exactness,
                         ::testing::Combine(::testing::Range(0, 8), ::testing::Bool(), ::testing::ValuesIn(paths())),
                         [](const auto& info) {
                           return scenes()[std::get<0>(info.param)].name +
                                  (std::get<1>(info.param) ? "_parallel_" : "_perspective_") +
                                  isaName(std::get<2>(info.param));
                         });

// Skipping for the other blend modes: MIP / MinIP brick skipping on vs off.
TEST(Exactness, ExtremeBlendModesSkipExactly) {
  const Scene s = scenes()[0];
  for (Isa isa : paths())
  for (BlendMode m : {BlendMode::Maximum, BlendMode::Minimum, BlendMode::Average})
    for (bool parallel : {true, false}) {
      const View view = orbitView(s.volume()->geometry(), 15.0, 5.0, parallel, 64);
      EngineOptions on;
      on.threads = 2;
      on.brickSize = 16;
      on.isa = isa;
      EngineOptions off = on;
      off.brickSkipping = off.entryPoints = off.cellCache = false;
      expectIdentical(renderWith(s, view, on, m), renderWith(s, view, off, m),
                      "blend " + std::to_string(int(m)) + (parallel ? " parallel" : " perspective"));
    }
}

// The blend modes of VTK's GPU mapper: additive skips what is transparent (bricks, octree nodes, cells),
// isosurface skips bricks holding no iso value between the ray's last scalar and the brick's range;
// both must leave the image bit for bit as it is, on every ISA (they run the scalar kernel) and thread
// count. The skips must actually happen here, or the test proves nothing.
TEST(Exactness, VtkBlendModesSkipExactly) {
  const auto vol = testing::ctHead();
  transfer::TransferFunction isoTF;
  isoTF.color = {{-1024, {0.9, 0.7, 0.6}}, {300, {1, 1, 0.9}}, {3071, {1, 1, 1}}};
  isoTF.opacity = {{-1024, 0.4}, {3071, 1.0}};
  struct Mode {
    BlendMode blend;
    bool shaded;
    transfer::TransferFunction tf;
  };
  const Mode modes[] = {{BlendMode::Additive, false, testing::boneTF()},
                        {BlendMode::OpacityWeightedAverage, false, testing::xrayRampTF(-1000, 3000)},
                        {BlendMode::Isosurface, true, isoTF},
                        {BlendMode::Isosurface, false, isoTF}};
  for (const Mode& m : modes)
    for (bool parallel : {true, false}) {
      const View view = orbitView(vol->geometry(), 25.0, 10.0, parallel, 72);
      Appearance a = appearance(m.shaded, 0.7);
      a.blend = m.blend;
      a.isoValues = {400, 1200};
      auto render = [&](EngineOptions o, std::uint64_t* skipped = nullptr) {
        Raycaster rc(o);
        rc.setVolume(vol);
        rc.setTransferFunction(m.tf);
        Image image = rc.render(a, view);
        if (skipped) *skipped = rc.lastStats().counters.bricksSkipped;
        return image;
      };
      EngineOptions on;
      on.threads = 2;
      on.brickSize = 16;
      std::uint64_t skipped = 0;
      const Image ref = render(on, &skipped);
      if (m.blend != BlendMode::OpacityWeightedAverage) EXPECT_GT(skipped, 0u) << int(m.blend);
      const std::string what = "blend " + std::to_string(int(m.blend)) + (parallel ? " parallel" : " perspective");
      EngineOptions off = on;
      off.brickSkipping = off.entryPoints = off.cellCache = off.gradientCache = false;
      expectIdentical(ref, render(off), what + ", skipping off");
      EngineOptions one = on;
      one.threads = 1;
      expectIdentical(ref, render(one), what + ", one thread");
      for (Isa isa : paths()) {
        EngineOptions path = on;
        path.isa = isa;
        expectIdentical(ref, render(path), what + ", " + isaName(isa));
      }
    }
}

// An isosurface crossing at the very first sample of a brick whose own values hold no iso value: a
// slab of 200 ending exactly at a brick face (voxels x < 16; 0 beyond), looked at along +x, so each
// ray's only crossing (200 -> 0 through 100) lies between the last sample of the first brick and the
// first of the next. Skipping the next brick because its range [0, 0] holds no iso value, without
// the ray's last scalar, would lose the whole surface.
TEST(Exactness, AnIsoCrossingAtABrickFaceIsKept) {
  volume::Geometry g;
  g.dims = {48, 20, 20};
  auto vol = std::make_shared<volume::Volume>(volume::VoxelType::UInt8, g);
  for (int z = 0; z < 20; ++z)
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 16; ++x) vol->setValue(x, y, z, 200);
  vol->updateRange();
  transfer::TransferFunction tf;
  tf.color = {{0, {1, 1, 1}}};
  tf.opacity = {{0, 0.8}, {255, 0.8}};
  Appearance a = appearance(false, 1.0);
  a.blend = BlendMode::Isosurface;
  a.isoValues = {100};
  View view;
  view.width = view.height = 16;
  view.camera.parallel = true;
  view.camera.parallelScale = 6.0;
  view.camera.position = {-100.0, 9.5, 9.5};
  view.camera.focalPoint = {0.0, 9.5, 9.5};
  view.camera.viewUp = {0.0, 0.0, 1.0};
  for (double offset : {0.3, 0.6, 0.9}) {  // where the samples fall in the face's cell
    view.camera.position.x = -100.0 + offset;
    EngineOptions on;
    on.brickSize = 16;
    on.threads = 1;
    EngineOptions off = on;
    off.brickSkipping = false;
    Raycaster rc(on), plain(off);
    rc.setVolume(vol);
    plain.setVolume(vol);
    rc.setTransferFunction(tf);
    plain.setTransferFunction(tf);
    const Image im = rc.render(a, view);
    EXPECT_GT(rc.lastStats().counters.bricksSkipped, 0u);
    EXPECT_NEAR(im.pixel(8, 8)[3], 0.8f, 1e-6f) << "offset " << offset << ": the surface at the brick face is drawn";
    expectIdentical(im, plain.render(a, view), "offset " + std::to_string(offset));
  }
}

// Cropping by regions (the scalar kernel's per-sample test) keeps every skip exact: cropped samples
// are simply not taken, and skips only pass samples that are transparent anyway.
TEST(Exactness, CroppingRegionsSkipExactly) {
  const Scene s = scenes()[0];
  const auto vol = s.volume();
  for (const std::uint32_t regions : {kCropCross, kCropInvertedFence, 0x5a5a5a5u})
    for (BlendMode m : {BlendMode::Composite, BlendMode::Maximum}) {
      View view = orbitView(vol->geometry(), 20.0, 30.0, false, 64);
      view.crop.enabled = true;
      view.crop.min = 0.3 * glm::dvec3(vol->dims());
      view.crop.max = 0.6 * glm::dvec3(vol->dims());
      view.crop.regions = regions;
      EngineOptions on;
      on.threads = 2;
      on.brickSize = 16;
      EngineOptions off = on;
      off.brickSkipping = off.entryPoints = off.cellCache = off.gradientCache = false;
      EngineOptions one = on;
      one.threads = 1;
      const Image ref = renderWith(s, view, on, m);
      const std::string what = "regions " + std::to_string(regions) + " blend " + std::to_string(int(m));
      expectIdentical(ref, renderWith(s, view, off, m), what + ", skipping off");
      expectIdentical(ref, renderWith(s, view, one, m), what + ", one thread");
      for (Isa isa : paths()) {
        EngineOptions path = on;
        path.isa = isa;
        expectIdentical(ref, renderWith(s, view, path, m), what + ", " + isaName(isa));
      }
    }
}

// A camera inside the volume (perspective) and cropping keep exactness too.
TEST(Exactness, CameraInsideAndCropped) {
  const Scene s = scenes()[1];
  const auto vol = s.volume();
  View view = orbitView(vol->geometry(), 0.0, 0.0, false, 72);
  view.camera.position = vol->geometry().centre() + glm::dvec3(0, -30, 10);
  view.camera.viewAngle = 90.0;
  for (bool crop : {false, true}) {
    view.crop.enabled = crop;
    view.crop.min = {40, 30, 10};
    view.crop.max = {200, 220, 90};
    for (Isa isa : paths()) {
      EngineOptions on;
      on.threads = 2;
      on.brickSize = 16;
      on.isa = isa;
      EngineOptions off = on;
      off.brickSkipping = off.entryPoints = off.cellCache = off.gradientCache = false;
      expectIdentical(renderWith(s, view, on), renderWith(s, view, off),
                      std::string(crop ? "inside, cropped " : "inside ") + isaName(isa));
    }
  }
}

}  // namespace
}  // namespace tessera::render

namespace tessera::render {
namespace {

// A small volume has block lists of fewer bricks than workers: its bricks are split into visits that
// run at once (reading, not writing, the cell cache). Same image as one thread, on every path.
TEST(Exactness, SmallVolumeSplitsBricksAcrossWorkers) {
  const auto vol = testing::fixture("sphere", {40, 40, 40}, volume::VoxelType::UInt8);
  const View view = orbitView(vol->geometry(), 25.0, 15.0, false, 128);
  for (Isa isa : paths())
    for (bool shaded : {false, true}) {
      Appearance a = appearance(shaded, 0.5);
      EngineOptions o;
      o.isa = isa;
      o.threads = 1;
      Raycaster one(o);
      one.setVolume(vol);
      one.setTransferFunction(testing::bandTF(60, 250));
      const Image ref = one.render(a, view);
      const std::uint64_t visitsAlone = one.lastStats().counters.brickVisits;
      for (int threads : {2, 7}) {
        o.threads = threads;
        Raycaster many(o);
        many.setVolume(vol);
        many.setTransferFunction(testing::bandTF(60, 250));
        for (int frame = 0; frame < 2; ++frame)  // the second frame reads the cells the first marked
          expectIdentical(ref, many.render(a, view),
                          std::string(isaName(isa)) + " threads " + std::to_string(threads) + " frame " + std::to_string(frame));
        EXPECT_GT(many.lastStats().counters.brickVisits, visitsAlone) << "bricks were not split";
      }
    }
}

}  // namespace
}  // namespace tessera::render

namespace tessera::render {
namespace {

// A volume wholly behind the eye: every ray misses, so the frame sets up no ray and projects no
// entry-point node (and shows nothing).
TEST(Exactness, VolumeBehindTheEyeNeedsNoRays) {
  const Scene s = scenes()[0];
  const auto vol = s.volume();
  for (bool parallel : {false, true}) {
    View view = orbitView(vol->geometry(), 0.0, 0.0, parallel, 64);
    const glm::dvec3 away = glm::normalize(view.camera.focalPoint - view.camera.position);
    view.camera.position = vol->geometry().centre() + 400.0 * away;  // past the volume, looking on
    view.camera.focalPoint = view.camera.position + away;
    EngineOptions o;
    o.threads = 2;
    Raycaster rc(o);
    rc.setVolume(vol);
    rc.setTransferFunction(s.tf());
    const Image img = rc.render(appearance(true, 1.0), view);
    EXPECT_EQ(rc.lastStats().counters.rays, 0u);
    EXPECT_EQ(rc.lastStats().counters.entryNodesProjected, 0u);
    for (float v : img.rgba) ASSERT_EQ(v, 0.0f);
  }
}

// The background of an integer volume that the transfer function maps to zero opacity is skipped even
// where opacity rises in the very next value (a ramp from the background up): integer voxels read
// exactly their own table entries, so their bins are not widened. With the widening of float volumes
// nothing would be skipped here.
TEST(Exactness, ABackgroundAtZeroOpacityIsSkippedNextToARamp) {
  const Scene s = scenes()[5];
  const auto vol = s.volume();
  const View view = orbitView(vol->geometry(), 20.0, 10.0, false, 64);
  for (Isa isa : paths()) {
    EngineOptions o;
    o.threads = 2;
    o.isa = isa;
    Raycaster rc(o);
    rc.setVolume(vol);
    rc.setTransferFunction(s.tf());
    rc.render(appearance(true, s.dt), view);
    const FrameCounters& c = rc.lastStats().counters;
    EXPECT_GT(c.skippedByEntryPoint + c.skippedByBrick + c.skippedByNode + c.skippedByCellCache, c.samples)
        << isaName(isa);
  }
}

}  // namespace
}  // namespace tessera::render
