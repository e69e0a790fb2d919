// SPDX-License-Identifier: MIT
// Offscreen export rendering: a multiplier renders more rays (never an upscale) with the same field of
// view, tiles stitch to the single render, progress rises to 1, a cancel stops the render.
#include "app/export/ExportRender.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/util/Error.h"
#include "tests/app/export/ExportTestScene.h"

namespace tessera::exporting {
namespace {

using testing::makeTestScene;

render::Image directRender(const volume::Volume& volume, const io::Scene& scene, int width, int height) {
  render::EngineOptions options = scene.engine;
  options.subsample = 1;
  render::Raycaster r(options);
  r.setVolume(std::shared_ptr<const volume::Volume>(std::shared_ptr<void>(), &volume));
  r.setTransferFunction(scene.transfer);
  render::View view = scene.view;
  view.width = width;
  view.height = height;
  return r.render(scene.appearance, view);
}

double maxDifference(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (std::isinf(a[i]) && a[i] == b[i]) continue;
    d = std::max(d, std::abs(double(a[i]) - double(b[i])));
  }
  return d;
}

TEST(ExportRender, ViewKeepsTheCameraAndMultipliesThePixels) {
  io::Scene scene = makeTestScene().scene;
  scene.view.depthLimit.assign(std::size_t(40) * 30, 1.0f);
  const render::View v = exportView(scene.view, 3);
  EXPECT_EQ(v.width, 120);
  EXPECT_EQ(v.height, 90);
  EXPECT_EQ(v.camera.position, scene.view.camera.position);
  EXPECT_EQ(v.camera.viewAngle, scene.view.camera.viewAngle);
  EXPECT_EQ(v.camera.parallelScale, scene.view.camera.parallelScale);
  EXPECT_EQ(v.camera.windowCenter, scene.view.camera.windowCenter);
  EXPECT_TRUE(v.depthLimit.empty()) << "opaque geometry is not exported";
  EXPECT_THROW(exportView(scene.view, 0), util::Error);
  EXPECT_THROW(exportView(scene.view, kMaxMultiplier + 1), util::Error);
  scene.view.width = 4096;
  EXPECT_THROW(exportView(scene.view, 5), util::Error) << "more than 16384 pixels per axis";
}

// Every pixel of a tile gets the ray it has in the full view.
TEST(ExportRender, TileRaysAreTheFullViewsRays) {
  for (const bool parallel : {false, true}) {
    render::View full = makeTestScene("sphere", parallel).scene.view;
    full.camera.windowCenter = {0.3, -0.15};
    full.width = 37;
    full.height = 23;
    const render::RayGenerator whole(full.camera, full.width, full.height);
    for (const auto& [y0, rows] : {std::pair{0, 5}, std::pair{5, 5}, std::pair{20, 3}, std::pair{0, 23}}) {
      const render::View tile = tileView(full, y0, rows);
      const render::RayGenerator part(tile.camera, tile.width, tile.height);
      for (int py = 0; py < rows; ++py)
        for (const int px : {0, 18, 36}) {
          const render::Ray a = whole.ray(px + 0.5, y0 + py + 0.5), b = part.ray(px + 0.5, py + 0.5);
          EXPECT_LT(glm::length(a.origin - b.origin), 1e-12) << parallel << " " << y0 << " " << py;
          EXPECT_LT(glm::length(a.direction - b.direction), 1e-12) << parallel << " " << y0 << " " << py;
        }
    }
  }
}

TEST(ExportRender, MultiplierRendersMoreRaysNotAnUpscale) {
  const testing::TestScene t = makeTestScene();
  const render::Image twice = renderForExport(*t.volume, t.scene, 2, {}, 1 << 14);  // one tile
  ASSERT_EQ(twice.width, 80);
  ASSERT_EQ(twice.height, 60);
  const render::Image direct = directRender(*t.volume, t.scene, 80, 60);
  EXPECT_EQ(std::memcmp(twice.rgba.data(), direct.rgba.data(), direct.rgba.size() * sizeof(float)), 0)
      << "the export at 2x is the raycaster's own 80 x 60 frame";

  // Not the 1x frame blown up: pixel-doubling it differs clearly from the 2x render.
  const render::Image once = renderForExport(*t.volume, t.scene, 1, {}, 1 << 14);
  std::vector<float> upscaled(twice.rgba.size());
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 80; ++x)
      for (int c = 0; c < 4; ++c) upscaled[(std::size_t(y) * 80 + x) * 4 + c] = once.pixel(x / 2, y / 2)[c];
  EXPECT_GT(maxDifference(upscaled, twice.rgba), 0.05);
}

TEST(ExportRender, TilesStitchToTheSingleRender) {
  for (const bool parallel : {false, true}) {
    testing::TestScene t = makeTestScene("sphere", parallel);
    t.scene.view.camera.windowCenter = {0.1, -0.2};
    const render::Image single = renderForExport(*t.volume, t.scene, 2, {}, 1 << 14);
    for (const int rows : {7, 16, 59}) {
      const render::Image tiled = renderForExport(*t.volume, t.scene, 2, {}, rows);
      EXPECT_LE(maxDifference(single.rgba, tiled.rgba), 1e-5) << "parallel " << parallel << ", rows " << rows;
      EXPECT_LE(maxDifference(single.depth, tiled.depth), 1e-4)
          << "parallel " << parallel << ", rows " << rows;
    }
  }
}

TEST(ExportRender, ProgressRisesToOneAndCancelStops) {
  const testing::TestScene t = makeTestScene();
  std::vector<double> seen;
  renderForExport(
      *t.volume, t.scene, 2,
      [&](double f) {
        seen.push_back(f);
        return true;
      },
      10);
  ASSERT_GE(seen.size(), 7u) << "0, then one report per tile of 10 rows (6 tiles)";
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));

  int calls = 0;
  try {
    renderForExport(
        *t.volume, t.scene, 2, [&](double) { return ++calls < 3; }, 10);
    ADD_FAILURE() << "not cancelled";
  } catch (const util::Error& e) {
    EXPECT_EQ(e.reason(), "cancelled");
  }
  EXPECT_EQ(calls, 3) << "no progress after the cancel";
}

TEST(ExportRender, RaycasterKeepsItsOptions) {
  const testing::TestScene t = makeTestScene();
  render::EngineOptions interactive = t.scene.engine;
  interactive.subsample = 4;
  render::Raycaster r(interactive);
  r.setVolume(t.volume);
  const render::Image image = renderForExport(r, t.scene, 1, {}, 0);
  EXPECT_EQ(image.width, 40);
  EXPECT_EQ(r.lastStats().subsample, 1) << "the export renders every pixel";
  EXPECT_EQ(r.options().subsample, 4) << "and gives the GUI's raycaster its options back";
}

}  // namespace
}  // namespace tessera::exporting
