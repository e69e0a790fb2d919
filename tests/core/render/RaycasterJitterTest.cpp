// SPDX-License-Identifier: MIT
// Jittered sampling (RenderContract.h: rayJitter, the lattice offset j, Appearance::jitter): the
// offset is a fixed dither of the pixel; each ray's lattice stays fixed (t_n = (n + j) dt), so the
// engine matches the reference with it, colour and depth; and it does what it is for - the rings of a
// coarse step (low-frequency error) turn into fine noise. Exactness with it (every acceleration off,
// thread counts, brick sizes, every ISA path) is in RaycasterExactnessTest and PacketKernelTest.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/render/Raycaster.h"
#include "core/render/RenderContract.h"
#include "tests/reference/ImageMetrics.h"
#include "tests/reference/ReferenceRenderer.h"
#include "tests/support/TestScenes.h"

namespace tessera::render {
namespace {

// Distance between two offsets on the unit circle (an offset of 0.99 is next to 0.01).
double circular(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, 1.0 - d);
}

TEST(Jitter, TheOffsetIsAFixedDitherOfThePixel) {
  constexpr int kSide = 64;
  std::vector<int> bins(16, 0);
  double sum = 0.0;
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) {
      const double j = rayJitter(x + 0.5, y + 0.5);
      ASSERT_GE(j, 0.0);
      ASSERT_LT(j, 1.0);
      EXPECT_EQ(j, rayJitter(x + 0.01, y + 0.99)) << "one offset per pixel";
      ++bins[std::size_t(j * 16.0)];
      sum += j;
      // Neighbours are far apart (R2: about 0.245 across, 0.430 down): no smooth patches that would
      // draw rings of their own.
      EXPECT_GT(circular(j, rayJitter(x + 1.5, y + 0.5)), 0.2);
      EXPECT_GT(circular(j, rayJitter(x + 0.5, y + 1.5)), 0.2);
    }
  EXPECT_NEAR(sum / (kSide * kSide), 0.5, 0.01);
  for (int b : bins) EXPECT_GT(b, kSide * kSide / 16 * 3 / 4) << "offsets cover [0, 1) evenly";
  EXPECT_EQ(rayJitter(-3.5, 7.5), rayJitter(-3.5, 7.5));  // pixels left of the image too
}

TEST(Jitter, TheLatticeSamplesOfASegmentAreExactlyThoseInIt) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const double dt = 0.05 + 2.0 * u(rng), j = u(rng);
    const double t0 = 100.0 * u(rng) - 10.0, t1 = t0 + 20.0 * u(rng);
    std::int64_t first = 0, last = -1;
    const double eps = 1e-9 * (1.0 + std::abs(t1));
    if (!sampleRange(t0, t1, dt, j, first, last)) {
      // No lattice point in [max(t0, 0), t1].
      const double lo = std::max(t0, 0.0);
      const double n = std::ceil(lo / dt - j);
      EXPECT_GT((n + j) * dt, t1 - eps);
      continue;
    }
    EXPECT_GE((double(first) + j) * dt, std::max(t0, 0.0) - eps);
    EXPECT_LE((double(last) + j) * dt, t1 + eps);
    EXPECT_LT((double(first - 1) + j) * dt, std::max(t0, 0.0) + eps);
    EXPECT_GT((double(last + 1) + j) * dt, t1 - eps);
    // The grazing sample of the same segment, had it held none, would sit at its midpoint.
    double tMid = 0.0;
    std::int64_t n = 0;
    ASSERT_TRUE(grazingSample(t0, t1, dt, j, tMid, n));
    EXPECT_LE(std::abs((double(n) + j) * dt - tMid), 0.5 * dt + eps);
  }
}

struct Frame {
  Image engine, reference, plain;
};

Frame renderBoth(const std::shared_ptr<const volume::Volume>& vol, const transfer::TransferFunction& tf,
                 Appearance a, const View& view) {
  Raycaster rc;
  rc.setVolume(vol);
  rc.setTransferFunction(tf);
  Frame f;
  f.plain = rc.render(a, view);
  a.jitter = true;
  f.engine = rc.render(a, view);
  f.reference = reference::renderReference(*vol, tf, a, view);
  return f;
}

TEST(Jitter, TheEngineMatchesTheReferenceInColourAndDepth) {
  const auto head = testing::ctHead();
  const double dt = 0.5 * std::min({head->geometry().spacing.x, head->geometry().spacing.y, head->geometry().spacing.z});
  struct Case {
    const char* name;
    transfer::TransferFunction tf;
    bool shaded;
    BlendMode blend;
    bool parallel;
  };
  transfer::TransferFunction iso;
  iso.color = {{-1024, {0.9, 0.7, 0.6}}, {3071, {1, 1, 1}}};
  iso.opacity = {{-1024, 0.3}, {3071, 1.0}};
  const Case cases[] = {{"bone shaded", testing::boneTF(), true, BlendMode::Composite, false},
                        {"bone parallel", testing::boneTF(), true, BlendMode::Composite, true},
                        {"x-ray", testing::xrayRampTF(-1000, 3000), true, BlendMode::Composite, false},
                        {"mip", testing::boneTF(), false, BlendMode::Maximum, false},
                        {"isosurface", iso, true, BlendMode::Isosurface, false}};
  for (const Case& c : cases) {
    Appearance a = testing::appearance(c.shaded, dt);
    a.blend = c.blend;
    if (c.blend == BlendMode::Isosurface) a.isoValues = {400.0, -500.0};
    const View view = testing::orbitView(head->geometry(), 35.0, 15.0, c.parallel, 96);
    const Frame f = renderBoth(head, c.tf, a, view);
    const reference::ImageError e = reference::compare(f.engine, f.reference);
    std::printf("[ jitter ] %-14s %s\n", c.name, reference::toString(e).c_str());
    EXPECT_LT(e.rmse, 3e-5) << c.name;
    EXPECT_LT(e.maxAbs, 3e-3) << c.name;
    EXPECT_GT(reference::rmse(f.engine, f.plain), 1e-5) << c.name << ": jitter changes nothing";
    // Depth: the distance of the first contribution, t_n = (n + j) dt.
    std::size_t both = 0, close = 0, shifted = 0;
    for (std::size_t i = 0; i < f.engine.depth.size(); ++i) {
      const float de = f.engine.depth[i], dr = f.reference.depth[i], dp = f.plain.depth[i];
      if (!std::isfinite(de) || !std::isfinite(dr)) continue;
      ++both;
      close += std::abs(de - dr) <= 1e-4f * (1.0f + dr);
      shifted += std::isfinite(dp) && std::abs(de - dp) > 1e-4f * (1.0f + dp);
    }
    ASSERT_GT(both, 500u) << c.name;
    EXPECT_GE(close, both - both / 500) << c.name << ": depths agree with the reference";
    EXPECT_GT(shifted, both / 4) << c.name << ": depths follow the offset lattice";
  }
}

// The point of it: at a coarse step a smooth surface shows rings - the error against the truth
// varies slowly across the image, in bands several pixels wide; jittered, the same error is spread
// into pixel-scale noise. Measured on the error with its local mean (over 13 x 13 pixels: what the
// coarse step shifts everywhere alike, jittered or not) taken out: its correlation between
// neighbouring pixels, high for bands, low for noise.
struct ErrorStructure {
  double neighbourCorrelation = 0.0, rms = 0.0;
};
ErrorStructure errorStructure(const Image& img, const Image& truth) {
  constexpr int kRadius = 6;
  const int w = img.width, h = img.height;
  std::vector<double> e(std::size_t(w) * h), d(std::size_t(w) * h, 0.0);
  std::vector<char> inside(std::size_t(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double v = 0.0;
      for (int c = 0; c < 3; ++c) v += img.pixel(x, y)[c] - truth.pixel(x, y)[c];
      e[std::size_t(y) * w + x] = v / 3.0;
    }
  // Only where the whole window lies on the surface (both images opaque), away from its silhouette.
  for (int y = kRadius; y < h - kRadius; ++y)
    for (int x = kRadius; x < w - kRadius; ++x) {
      bool all = true;
      double mean = 0.0;
      for (int dy = -kRadius; dy <= kRadius && all; ++dy)
        for (int dx = -kRadius; dx <= kRadius; ++dx) {
          all = all && truth.pixel(x + dx, y + dy)[3] > 0.99f;
          mean += e[std::size_t(y + dy) * w + (x + dx)];
        }
      if (!all) continue;
      inside[std::size_t(y) * w + x] = 1;
      d[std::size_t(y) * w + x] = e[std::size_t(y) * w + x] - mean / double((2 * kRadius + 1) * (2 * kRadius + 1));
    }
  double sum2 = 0.0, cross = 0.0;
  std::size_t n = 0, pairs = 0;
  for (int y = 0; y + 1 < h; ++y)
    for (int x = 0; x + 1 < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      if (!inside[i]) continue;
      sum2 += d[i] * d[i];
      ++n;
      for (const std::size_t j : {i + 1, i + std::size_t(w)})
        if (inside[j]) {
          cross += d[i] * d[j];
          ++pairs;
        }
    }
  ErrorStructure out;
  if (n == 0 || pairs == 0 || sum2 == 0.0) return out;
  out.rms = std::sqrt(sum2 / double(n));
  out.neighbourCorrelation = (cross / double(pairs)) / (sum2 / double(n));
  return out;
}

TEST(Jitter, RingsBecomeFineNoise) {
  // A smooth sphere behind a sharp, opaque step of its field, at a step of 2.5 voxels: concentric
  // rings, where the first sample past the step falls a little deeper or shallower into it.
  const auto sphere = testing::fixture("sphere", {64, 64, 64}, volume::VoxelType::UInt8);
  transfer::TransferFunction tf;
  tf.color = {{0, {0.9, 0.8, 0.7}}};
  tf.opacity = {{0, 0.0}, {120, 0.0}, {126, 1.0}, {255, 1.0}};
  const View view = testing::orbitView(sphere->geometry(), 20.0, 10.0, false, 128, 2.5);
  Appearance coarse = testing::appearance(true, 2.5);
  Appearance fine = coarse;
  fine.sampleDistance = coarse.sampleDistance / 8.0;
  const Image truth = reference::renderReference(*sphere, tf, fine, view);
  Raycaster rc;
  rc.setVolume(sphere);
  rc.setTransferFunction(tf);
  const Image plain = rc.render(coarse, view);
  coarse.jitter = true;
  const Image jittered = rc.render(coarse, view);
  const ErrorStructure p = errorStructure(plain, truth), j = errorStructure(jittered, truth);
  const double rmsePlain = reference::rmse(plain, truth), rmseJittered = reference::rmse(jittered, truth);
  std::printf("[ jitter ] neighbour correlation of the error plain %.3f jittered %.3f (its rms %.5f, %.5f); "
              "rmse plain %.5f jittered %.5f\n",
              p.neighbourCorrelation, j.neighbourCorrelation, p.rms, j.rms, rmsePlain, rmseJittered);
  EXPECT_GT(p.neighbourCorrelation, 0.6) << "without jitter the error draws bands (the scene shows rings)";
  EXPECT_LT(j.neighbourCorrelation, 0.3) << "jittered, it is pixel-scale noise";
  EXPECT_LT(rmseJittered, 1.5 * rmsePlain) << "for about the same pixel error";
}

}  // namespace
}  // namespace tessera::render
