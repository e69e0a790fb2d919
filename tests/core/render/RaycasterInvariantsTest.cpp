// SPDX-License-Identifier: MIT
// Metamorphic tests: transformations of the whole scene that must not change the picture (or must
// change it in a known way), checked without a reference image, for every blend mode and both
// projections:
//   * mirroring the volume's voxels along x and the camera in the plane through the volume's centre
//     mirrors the image left to right;
//   * translating the volume and the camera together (by a metre and more) changes nothing;
//   * scaling the spacing, the camera, the sample distance and the opacity unit distance together
//     changes nothing.
// "Nothing" means float rounding: the sample positions are the same in index space but are computed
// from different world coordinates.
#include <gtest/gtest.h>

#include <cmath>

#include "core/render/Raycaster.h"
#include "tests/reference/ImageMetrics.h"
#include "tests/support/TestScenes.h"

namespace tessera::render {
namespace {

constexpr double kRounding = 2e-4;  // largest channel difference allowed (float positions and weights)

struct Case {
  BlendMode blend;
  bool parallel;
  bool shaded;
};

std::shared_ptr<volume::Volume> makeVolume(const glm::dvec3& spacing, const glm::dvec3& origin) {
  auto v = testing::fixture("marschner-lobb", {33, 29, 25}, volume::VoxelType::UInt8);
  auto copy = std::make_shared<volume::Volume>(*v);
  copy->geometry().spacing = spacing;
  copy->geometry().origin = origin;
  return copy;
}

Image render(const std::shared_ptr<volume::Volume>& v, const Appearance& a, const View& view) {
  EngineOptions o;
  o.threads = 2;
  o.brickSize = 16;
  Raycaster r(o);
  r.setVolume(v);
  r.setTransferFunction(testing::bandTF(0.35 * 255, 0.75 * 255));
  return r.render(a, view);
}

Appearance appearanceFor(const Case& c, double sampleDistance) {
  Appearance a = testing::appearance(c.shaded, sampleDistance);
  a.blend = c.blend;
  a.opacityUnitDistance = 2.0 * sampleDistance;
  return a;
}

Image mirroredLeftRight(const Image& im) {
  Image out = im;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      for (int c = 0; c < 4; ++c)
        out.rgba[(std::size_t(y) * im.width + x) * 4 + c] = im.rgba[(std::size_t(y) * im.width + (im.width - 1 - x)) * 4 + c];
  return out;
}

class Invariants : public ::testing::TestWithParam<Case> {};

TEST_P(Invariants, MirroringVolumeAndCameraMirrorsTheImage) {
  const Case c = GetParam();
  const auto v = makeVolume({0.8, 1.1, 1.3}, {0, 0, 0});
  auto m = std::make_shared<volume::Volume>(*v);
  const glm::ivec3 d = v->dims();
  for (int k = 0; k < d.z; ++k)
    for (int j = 0; j < d.y; ++j)
      for (int i = 0; i < d.x; ++i) m->setValue(i, j, k, v->value(d.x - 1 - i, j, k));
  m->updateRange();
  const View view = testing::orbitView(v->geometry(), 30.0, 20.0, c.parallel, 64);
  View mirrored = view;
  const double plane = v->geometry().centre().x;
  const auto reflect = [&](glm::dvec3 p) { return glm::dvec3(2.0 * plane - p.x, p.y, p.z); };
  mirrored.camera.position = reflect(view.camera.position);
  mirrored.camera.focalPoint = reflect(view.camera.focalPoint);
  mirrored.camera.viewUp = {-view.camera.viewUp.x, view.camera.viewUp.y, view.camera.viewUp.z};
  const Appearance a = appearanceFor(c, 0.4);
  const Image original = render(v, a, view);
  const Image flipped = render(m, a, mirrored);
  ASSERT_GT(reference::maxAbs(original, Image(original.width, original.height)), 0.05) << "the scene shows something";
  EXPECT_LT(reference::maxAbs(mirroredLeftRight(original), flipped), kRounding);
  EXPECT_GT(reference::maxAbs(original, flipped), 0.05) << "the view is not left-right symmetric itself (else this proves nothing)";
}

TEST_P(Invariants, TranslatingVolumeAndCameraChangesNothing) {
  const Case c = GetParam();
  const glm::dvec3 shift(1250.0, -3100.5, 780.25);  // metres away: float positions lose digits
  const auto v = makeVolume({0.8, 1.1, 1.3}, {0, 0, 0});
  const auto t = makeVolume({0.8, 1.1, 1.3}, shift);
  const View view = testing::orbitView(v->geometry(), -40.0, 10.0, c.parallel, 64);
  View moved = view;
  moved.camera.position += shift;
  moved.camera.focalPoint += shift;
  const Appearance a = appearanceFor(c, 0.4);
  EXPECT_LT(reference::maxAbs(render(v, a, view), render(t, a, moved)), kRounding);
}

TEST_P(Invariants, ScalingSpacingAndCameraTogetherChangesNothing) {
  const Case c = GetParam();
  const double k = 7.25;
  const auto v = makeVolume({0.8, 1.1, 1.3}, {0, 0, 0});
  const auto s = makeVolume(glm::dvec3(0.8, 1.1, 1.3) * k, {0, 0, 0});
  const View view = testing::orbitView(v->geometry(), 75.0, -25.0, c.parallel, 64);
  View scaled = view;
  scaled.camera.position *= k;
  scaled.camera.focalPoint *= k;
  scaled.camera.parallelScale *= k;
  Appearance a = appearanceFor(c, 0.4);
  Appearance as = appearanceFor(c, 0.4 * k);
  EXPECT_LT(reference::maxAbs(render(v, a, view), render(s, as, scaled)), kRounding);
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  static const char* names[] = {"Composite", "Maximum", "Minimum", "Average"};
  return std::string(names[int(info.param.blend)]) + (info.param.parallel ? "Parallel" : "Perspective") +
         (info.param.shaded ? "Shaded" : "");
}

const Case kCases[] = {{BlendMode::Composite, false, true}, {BlendMode::Composite, true, false},
                       {BlendMode::Maximum, false, false},  {BlendMode::Minimum, true, false},
                       {BlendMode::Average, false, false}};

INSTANTIATE_TEST_SUITE_P(Scenes, Invariants, ::testing::ValuesIn(kCases), caseName);

}  // namespace
}  // namespace tessera::render
