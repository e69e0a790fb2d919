// SPDX-License-Identifier: MIT
// A volume split in two halves, each rendered on its own and the two images composited, equals the
// whole volume rendered at once (what a distributed renderer relies on). Each half carries one ghost
// slice beyond the split and a crop box that stops its samples at the split plane, so both halves
// reconstruct and shade every sample exactly as the whole volume does; since a ray's samples sit at
// t_n = n * dt from its origin whichever box it crosses, the halves take the whole ray's samples
// between them. Composite blending: front half over back half (premultiplied). Maximum: the pixel of
// the larger maximum, which for an opacity rising with the value is the pixel with the larger alpha.
#include <gtest/gtest.h>

#include "core/render/Raycaster.h"
#include "core/volume/Crop.h"
#include "tests/reference/ImageMetrics.h"
#include "tests/support/EngineChecks.h"
#include "tests/support/TestScenes.h"

namespace tessera::render {
namespace {

struct Half {
  std::shared_ptr<volume::Volume> volume;
  CropBox crop;
};

// Voxels [lo, hi] along `axis` (inclusive, global indices), plus one ghost slice on each side that
// exists, cropped back to [lo, hi].
Half half(const volume::Volume& whole, int axis, int lo, int hi) {
  const glm::ivec3 dims = whole.geometry().dims;
  glm::ivec3 from(0), to = dims;
  from[axis] = std::max(lo - 1, 0);
  to[axis] = std::min(hi + 2, dims[axis]);
  Half h;
  h.volume = std::make_shared<volume::Volume>(volume::crop(whole, from, to));
  h.crop.enabled = true;
  h.crop.min = glm::dvec3(0.0);
  h.crop.max = glm::dvec3(to - from - 1);
  h.crop.min[axis] = lo - from[axis];
  h.crop.max[axis] = hi - from[axis];
  return h;
}

Image renderHalf(const testing::EngineCase& c, const Half& h) {
  View v = c.view;
  v.crop = h.crop;
  return testing::renderEngine(h.volume, c.tf, c.appearance, v, testing::checkOptions());
}

Image over(const Image& front, const Image& back) {
  Image out = front;
  for (std::size_t p = 0; p < out.rgba.size(); p += 4)
    for (int ch = 0; ch < 4; ++ch) out.rgba[p + ch] += (1.0f - front.rgba[p + 3]) * back.rgba[p + ch];
  return out;
}

Image brighter(const Image& a, const Image& b) {
  Image out = a;
  for (std::size_t p = 0; p < out.rgba.size(); p += 4)
    if (b.rgba[p + 3] > a.rgba[p + 3])
      for (int ch = 0; ch < 4; ++ch) out.rgba[p + ch] = b.rgba[p + ch];
  return out;
}

struct Split {
  int axis;
  int at;           // the first half holds voxels [0, at], the second [at, dims - 1]
  double azimuth;   // the orbit camera, which decides which half is in front
  double elevation;
  bool firstInFront;
};

TEST(SplitVolume, TwoHalvesCompositedEqualTheWhole) {
  const Split splits[] = {{2, 21, 20.0, -50.0, true}, {0, 17, 70.0, 15.0, false}, {1, 8, -20.0, 10.0, true}};
  for (const Split& s : splits) {
    for (BlendMode m : {BlendMode::Composite, BlendMode::Maximum}) {
      testing::EngineCase c = testing::sphereCase({40, 36, 44}, glm::dvec3(0.9, 1.0, 1.2), volume::VoxelType::Int16);
      if (m == BlendMode::Maximum) c.tf = testing::xrayRampTF(0, 4095);
      c.appearance.blend = m;
      c.appearance.terminationThreshold = 1.0;  // a ray stopped early in the front half would differ
      c.view = testing::orbitView(c.volume->geometry(), s.azimuth, s.elevation, false, 64);
      const std::string what = "split axis " + std::to_string(s.axis) + " at " + std::to_string(s.at) +
                               (m == BlendMode::Maximum ? ", maximum" : ", composite");
      const Image whole = testing::renderEngine(c, testing::checkOptions());
      const int last = c.volume->geometry().dims[s.axis] - 1;
      const Image a = renderHalf(c, half(*c.volume, s.axis, 0, s.at));
      const Image b = renderHalf(c, half(*c.volume, s.axis, s.at, last));
      ASSERT_GT(testing::totalAlpha(a), 2.0) << what << ": both halves must show something";
      ASSERT_GT(testing::totalAlpha(b), 2.0) << what << ": both halves must show something";
      const Image joined = m == BlendMode::Maximum ? brighter(a, b) : s.firstInFront ? over(a, b) : over(b, a);
      const reference::ImageError err = reference::compare(joined, whole);
      EXPECT_LT(err.maxAbs, 2e-4) << what << ": " << reference::toString(err);
      // The order matters: the wrong one is visibly different (so the test sees which half is in front).
      if (m == BlendMode::Composite) {
        const Image wrong = s.firstInFront ? over(b, a) : over(a, b);
        EXPECT_GT(reference::maxAbs(wrong, whole), 0.02) << what;
      }
    }
  }
}

}  // namespace
}  // namespace tessera::render
