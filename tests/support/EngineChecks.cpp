// SPDX-License-Identifier: MIT
#include "tests/support/EngineChecks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "core/render/Raycaster.h"
#include "tests/reference/ImageMetrics.h"
#include "tests/reference/ReferenceRenderer.h"
#include "tests/support/TestScenes.h"

namespace tessera::testing {

EngineCase sphereCase(glm::ivec3 dims, glm::dvec3 spacing, volume::VoxelType type) {
  volume::FixtureSpec s;
  s.name = "sphere";
  s.dims = dims;
  s.type = type;
  s.spacing = spacing;
  EngineCase c;
  c.volume = std::make_shared<volume::Volume>(volume::makeFixture(s));
  const double top = volume::fixtureValueScale(type);
  c.tf = bandTF(0.2 * top, 1.0 * top);
  const double minSpacing = std::min({spacing.x, spacing.y, spacing.z});
  c.appearance = appearance(true, 0.5 * minSpacing);
  c.appearance.opacityUnitDistance = minSpacing;
  c.view = orbitView(c.volume->geometry(), 25.0, 15.0, false, 48);
  return c;
}

render::EngineOptions checkOptions(bool accelerations) {
  render::EngineOptions o;
  o.threads = 2;
  o.brickSize = 8;
  o.entryPoints = o.cellCache = o.brickSkipping = o.gradientCache = accelerations;
  return o;
}

render::Image renderEngine(const std::shared_ptr<const volume::Volume>& volume, const transfer::TransferFunction& tf,
                           const render::Appearance& appearance, const render::View& view,
                           const render::EngineOptions& options) {
  render::Raycaster r(options);
  r.setVolume(volume);
  r.setTransferFunction(tf);
  return r.render(appearance, view);
}

render::Image renderEngine(const EngineCase& c, const render::EngineOptions& options) {
  return renderEngine(c.volume, c.tf, c.appearance, c.view, options);
}

render::Image checkAgainstReference(const EngineCase& c, const std::string& what, double rmseBound, double maxBound) {
  const render::Image fast = renderEngine(c, checkOptions(true));
  const render::Image plain = renderEngine(c, checkOptions(false));
  EXPECT_TRUE(reference::identical(fast, plain))
      << what << ": accelerations change the image, max abs " << reference::maxAbs(fast, plain);
  const render::Image ref = reference::renderReference(*c.volume, c.tf, c.appearance, c.view);
  const reference::ImageError err = reference::compare(fast, ref);
  EXPECT_LT(err.rmse, rmseBound) << what << ": " << reference::toString(err);
  EXPECT_LT(err.maxAbs, maxBound) << what << ": " << reference::toString(err);
  const auto bad = std::find_if(fast.rgba.begin(), fast.rgba.end(),
                                [](float v) { return !(std::isfinite(v) && v >= 0.0f && v <= 1.0f + 1e-6f); });
  EXPECT_TRUE(bad == fast.rgba.end()) << what << ": pixel value " << (bad == fast.rgba.end() ? 0.0f : *bad);
  return fast;
}

std::vector<render::Image> checkEveryBlendMode(EngineCase c, const std::string& what, double rmseBound,
                                               double maxBound) {
  std::vector<render::Image> images;
  // Isosurface without values of its own: three through the volume's range.
  if (c.appearance.isoValues.empty()) {
    const double lo = c.volume->minValue(), hi = c.volume->maxValue();
    c.appearance.isoValues = {lo + 0.25 * (hi - lo), lo + 0.5 * (hi - lo), lo + 0.75 * (hi - lo)};
  }
  for (int m = 0; m < int(std::size(render::kBlendModeNames)); ++m) {
    c.appearance.blend = render::BlendMode(m);
    images.push_back(checkAgainstReference(c, what + " (" + std::string(render::kBlendModeNames[m]) + ")", rmseBound, maxBound));
  }
  return images;
}

double totalAlpha(const render::Image& image) {
  double a = 0.0;
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) a += image.rgba[i];
  return a;
}

render::View parallelAlongZ(const glm::dvec3& centre, double distance, int size, double halfHeight) {
  render::View view;
  view.width = view.height = size;
  view.camera.position = centre - glm::dvec3(0, 0, distance);
  view.camera.focalPoint = centre;
  view.camera.viewUp = {0, 1, 0};
  view.camera.parallel = true;
  view.camera.parallelScale = halfHeight;
  return view;
}

void expectIdentical(const render::Image& a, const render::Image& b, const std::string& what) {
  ASSERT_EQ(a.width, b.width);
  EXPECT_TRUE(reference::identical(a, b)) << what << ": " << reference::differingPixels(a, b)
                                          << " pixels differ, max abs " << reference::maxAbs(a, b);
  EXPECT_EQ(a.depth, b.depth) << what << ": depth differs";
}

}  // namespace tessera::testing
