// SPDX-License-Identifier: MIT
#pragma once
// Offscreen full-quality rendering for export: the scene's view at multiplier times its pixel count per
// axis, rendered (never upscaled) with the engine at full resolution, in horizontal tiles so that long
// renders report progress and can be cancelled.
//
// Size: width * m x height * m. The field of view stays: the camera (position, focal point, view-up,
// view angle, parallel scale, window centre) is unchanged, because Camera.h defines the vertical extent
// by the angle / scale and the horizontal one by the aspect, which m does not change. Only the number
// of rays grows.
// Engine: the scene's options (accelerations, early termination, brick size, threads) but subsampling
// off (subsample 1): an export is never an interactive frame.
// Tiles: rows [y0, y0 + h) of a W x H view are a W x h view whose vertical extent is h / H of the full
// one (perspective: tan(angle'/2) = tan(angle/2) * h / H; parallel: scale' = scale * h / H) and whose
// window centre moves the tile's rows into place:
//   windowCenter'.y = (H - 2 y0 - h + windowCenter.y * H) / h,   windowCenter'.x = windowCenter.x.
// RayGenerator then gives every pixel the ray it has in the full view, up to the rounding of that
// angle (about 1e-16 relative), so stitched tiles equal one render within float rounding (tested).
// Opaque geometry (View::depthLimit) is not part of an export: it is cleared.
// Progress and cancel: progress(fraction) after every tile and, between, whenever the engine polls its
// abort check (between block lists) at most every 50 ms; returning false stops the render within one
// block list and throws util::Error("<export>", "", "cancelled").
#include <functional>
#include <memory>

#include "core/io/Scene.h"
#include "core/render/PreparedVolume.h"
#include "core/render/Raycaster.h"
#include "core/util/Progress.h"
#include "core/volume/Volume.h"

namespace tessera::exporting {

// Progress in [0, 1]; return false to cancel (util::Progress, the one progress type).
using util::Progress;

inline constexpr int kMaxMultiplier = 8;

// The export's view: the same camera, width and height times the multiplier (1..kMaxMultiplier; the
// result at most 16384 pixels per axis), depth limit cleared. util::Error("<export>", "multiplier", ...)
// when out of range.
render::View exportView(const render::View& view, int multiplier);

// The view of rows [firstRow, firstRow + rows) of `full` (see above).
render::View tileView(const render::View& full, int firstRow, int rows);

// Rows per tile when the caller leaves it to us (tileRows 0): about 256 K pixels per tile, at least 16
// rows, at most the whole image.
int automaticTileRows(int width, int height);

// Renders `view` in tiles of tileRows rows (0: automaticTileRows) with a raycaster that already holds
// the volume, transfer function and options; the tiles are stitched into one image (rgba and depth).
render::Image renderTiled(render::Raycaster& raycaster, const render::Appearance& appearance,
                          const render::View& view, int tileRows, const Progress& progress);

// The scene's engine options as an export uses them (subsample 1).
render::EngineOptions exportEngineOptions(const render::EngineOptions& options);

// Gives a raycaster the export's engine options (with its own brick size: it holds the volume bricked
// already) and the scene's transfer function for a scope, and
// its previous options back at the end (also when an export throws).
class ScopedExportSetup {
 public:
  ScopedExportSetup(render::Raycaster& raycaster, const io::Scene& scene);
  ~ScopedExportSetup();
  ScopedExportSetup(const ScopedExportSetup&) = delete;
  ScopedExportSetup& operator=(const ScopedExportSetup&) = delete;

 private:
  render::Raycaster& raycaster_;
  render::EngineOptions saved_;
};

// The whole export render of the scene at the multiplier. The raycaster overload sets its transfer
// function and options (restoring the options afterwards) and needs the volume already set; the
// volume overload makes its own raycaster (bricking the volume once).
render::Image renderForExport(render::Raycaster& raycaster, const io::Scene& scene, int multiplier,
                              const Progress& progress = {}, int tileRows = 0);
render::Image renderForExport(const volume::Volume& volume, const io::Scene& scene, int multiplier,
                              const Progress& progress = {}, int tileRows = 0);

// A raycaster that holds the volume (not copied: it must outlive the raycaster) with the export's
// engine options; ScopedExportSetup or renderForExport gives it the transfer function. Bricking polls
// progress(0.0) for a cancel (util::Error "cancelled"); the export's fraction starts after it.
std::unique_ptr<render::Raycaster> exportRaycaster(const volume::Volume& volume, const io::Scene& scene,
                                                   const Progress& progress = {});
// The same from bricks prepared for the volume's voxels: nothing is bricked (the engine options take
// the bricks' size, which changes no pixel: images are the same at every brick size).
std::unique_ptr<render::Raycaster> exportRaycaster(const std::shared_ptr<const render::PreparedVolume>& bricks,
                                                   const std::shared_ptr<const volume::Volume>& volume,
                                                   const io::Scene& scene);

}  // namespace tessera::exporting
