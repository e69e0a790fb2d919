// SPDX-License-Identifier: MIT
#include "app/export/ExportRender.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "core/util/Error.h"

namespace tessera::exporting {
namespace {

constexpr const char* kSource = "<export>";
constexpr int kMaxPixelsPerAxis = 16384;  // render::View's limit
constexpr std::size_t kTilePixels = std::size_t(1) << 18;
constexpr auto kProgressInterval = std::chrono::milliseconds(50);

[[noreturn]] void cancelled() {
  throw util::Error(kSource, "", "cancelled");
}

}  // namespace

render::View exportView(const render::View& view, int multiplier) {
  if (multiplier < 1 || multiplier > kMaxMultiplier)
    throw util::Error(
        kSource, "multiplier",
        "must lie in [1, " + std::to_string(kMaxMultiplier) + "], got " + std::to_string(multiplier));
  if (std::max(view.width, view.height) > kMaxPixelsPerAxis / multiplier)
    throw util::Error(kSource, "multiplier",
                      std::to_string(view.width) + "x" + std::to_string(view.height) + " times " +
                          std::to_string(multiplier) + " exceeds " + std::to_string(kMaxPixelsPerAxis) +
                          " pixels per axis");
  render::View out = view;
  out.width = view.width * multiplier;
  out.height = view.height * multiplier;
  out.depthLimit.clear();
  return out;
}

render::View tileView(const render::View& full, int firstRow, int rows) {
  render::View tile = full;
  tile.height = rows;
  tile.depthLimit.clear();
  render::Camera& c = tile.camera;
  const double fraction = double(rows) / double(full.height);
  if (c.parallel)
    c.parallelScale = full.camera.parallelScale * fraction;
  else
    c.viewAngle =
        glm::degrees(2.0 * std::atan(std::tan(glm::radians(full.camera.viewAngle) * 0.5) * fraction));
  const double H = full.height, y0 = firstRow, h = rows;
  c.windowCenter.y = (H - 2.0 * y0 - h + full.camera.windowCenter.y * H) / h;
  return tile;
}

int automaticTileRows(int width, int height) {
  const int rows = int((kTilePixels + std::size_t(width) - 1) / std::size_t(std::max(width, 1)));
  return std::clamp(rows, std::min(16, height), std::max(height, 1));
}

render::Image renderTiled(render::Raycaster& raycaster, const render::Appearance& appearance,
                          const render::View& view, int tileRows, const Progress& progress) {
  view.validate();
  const int rowsPerTile =
      tileRows > 0 ? std::min(tileRows, view.height) : automaticTileRows(view.width, view.height);
  render::Image image(view.width, view.height);
  bool stop = false;
  double done = 0.0;
  auto lastReport = std::chrono::steady_clock::now();
  const render::AbortCheck abort = [&] {
    if (stop) return true;
    const auto now = std::chrono::steady_clock::now();
    if (progress && now - lastReport >= kProgressInterval) {
      lastReport = now;
      stop = !progress(done);
    }
    return stop;
  };
  if (progress && !progress(0.0)) cancelled();
  for (int y0 = 0; y0 < view.height; y0 += rowsPerTile) {
    const int rows = std::min(rowsPerTile, view.height - y0);
    const render::Image tile = raycaster.render(appearance, tileView(view, y0, rows), abort);
    if (stop || raycaster.lastStats().aborted) cancelled();
    const std::size_t pixels = std::size_t(view.width) * std::size_t(rows);
    const std::size_t first = std::size_t(y0) * std::size_t(view.width);
    std::copy(tile.rgba.begin(), tile.rgba.begin() + std::ptrdiff_t(pixels * 4),
              image.rgba.begin() + std::ptrdiff_t(first * 4));
    std::copy(tile.depth.begin(), tile.depth.begin() + std::ptrdiff_t(pixels),
              image.depth.begin() + std::ptrdiff_t(first));
    done = double(y0 + rows) / double(view.height);
    lastReport = std::chrono::steady_clock::now();
    if (progress && !progress(done)) cancelled();
  }
  return image;
}

render::EngineOptions exportEngineOptions(const render::EngineOptions& options) {
  render::EngineOptions out = options;
  out.subsample = 1;
  out.upsample = true;
  return out;
}

ScopedExportSetup::ScopedExportSetup(render::Raycaster& raycaster, const io::Scene& scene)
    : raycaster_(raycaster), saved_(raycaster.options()) {
  // The raycaster's own brick size: it holds the volume bricked already, and no pixel depends on it.
  render::EngineOptions options = exportEngineOptions(scene.engine);
  options.brickSize = saved_.brickSize;
  raycaster.setOptions(options);
  raycaster.setTransferFunction(scene.transfer);
}

ScopedExportSetup::~ScopedExportSetup() {
  try {
    raycaster_.setOptions(saved_);
  } catch (...) {  // cannot happen: the saved options were valid when they were set
  }
}

render::Image renderForExport(render::Raycaster& raycaster, const io::Scene& scene, int multiplier,
                              const Progress& progress, int tileRows) {
  const render::View view = exportView(scene.view, multiplier);
  const ScopedExportSetup setup(raycaster, scene);
  return renderTiled(raycaster, scene.appearance, view, tileRows, progress);
}

std::unique_ptr<render::Raycaster> exportRaycaster(const volume::Volume& volume, const io::Scene& scene,
                                                   const Progress& progress) {
  auto raycaster = std::make_unique<render::Raycaster>(exportEngineOptions(scene.engine));
  // Not owned: the aliasing constructor with an empty owner; the caller keeps the volume alive.
  const std::shared_ptr<const volume::Volume> unowned(std::shared_ptr<void>(), &volume);
  if (progress && !progress(0.0)) cancelled();
  raycaster->setVolume(unowned, [&](double) { return !progress || progress(0.0); });
  return raycaster;
}

std::unique_ptr<render::Raycaster> exportRaycaster(const std::shared_ptr<const render::PreparedVolume>& bricks,
                                                   const std::shared_ptr<const volume::Volume>& volume,
                                                   const io::Scene& scene) {
  render::EngineOptions options = exportEngineOptions(scene.engine);
  options.brickSize = bricks->brickSize;
  auto raycaster = std::make_unique<render::Raycaster>(options);
  raycaster->setVolume(bricks, volume);
  return raycaster;
}

render::Image renderForExport(const volume::Volume& volume, const io::Scene& scene, int multiplier,
                              const Progress& progress, int tileRows) {
  const std::unique_ptr<render::Raycaster> raycaster = exportRaycaster(volume, scene, progress);
  return renderForExport(*raycaster, scene, multiplier, progress, tileRows);
}

}  // namespace tessera::exporting
