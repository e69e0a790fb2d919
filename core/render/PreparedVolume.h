// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::PreparedVolume - a volume bricked ahead of time, away from the thread that renders.
//
// Bricking (a padded copy plus min-max octrees) is the slow part of showing a new volume: a fraction of
// a second for a CT series, seconds for a gigabyte. An application builds it on its loading thread,
// behind its progress dialog and with its Cancel (prepareVolume), and hands the result to the engine
// (Raycaster::setVolume(prepared)) or to the VTK mapper (vtkTesseraVolumeMapper::SetPreparedVolume),
// which then render the first frame without bricking. Immutable once built; shared by pointer.
#include <memory>

#include "core/util/Progress.h"
#include "core/volume/BrickedVolume.h"

namespace tessera::render {

struct PreparedVolume {
  std::shared_ptr<const volume::Volume> volume;
  std::shared_ptr<const volume::BrickedVolume> bricked;
  int brickSize = 0;
  double brickingMs = 0.0;

  // True when `v` is this volume's voxels - the same memory, type, dims and geometry - so that these
  // bricks are exactly what bricking `v` would build.
  bool holds(const volume::Volume& v) const;
  // True when `v` has these voxels (the same memory, type and dims) whatever its placement: the bricks
  // serve it (bricks hold values, not positions).
  bool sharesVoxels(const volume::Volume& v) const;
};

// Bricks `volume` at `brickSize` (a power of two, as EngineOptions::brickSize) on a pool of `threads`
// workers of its own (0: one per hardware thread), calling `progress` on this thread; a false return
// cancels (util::Error "cancelled"). Throws util::Error for a missing volume or a bad brick size.
std::shared_ptr<const PreparedVolume> prepareVolume(std::shared_ptr<const volume::Volume> volume, int brickSize,
                                                    int threads = 0, const util::Progress& progress = {});

}  // namespace tessera::render
