// SPDX-License-Identifier: MIT
#include "core/render/PreparedVolume.h"

#include "core/render/RenderSettings.h"

#include "core/util/Error.h"
#include "core/util/ThreadPool.h"
#include "core/util/Timer.h"

namespace tessera::render {

bool PreparedVolume::holds(const volume::Volume& v) const {
  if (!volume) return false;
  const volume::Geometry &a = volume->geometry(), &b = v.geometry();
  return volume->bytes() == v.bytes() && volume->type() == v.type() && a.dims == b.dims && a.spacing == b.spacing &&
         a.origin == b.origin && a.direction == b.direction;
}

bool PreparedVolume::sharesVoxels(const volume::Volume& v) const {
  return volume && volume->bytes() == v.bytes() && volume->type() == v.type() && volume->dims() == v.dims();
}

std::shared_ptr<const PreparedVolume> prepareVolume(std::shared_ptr<const volume::Volume> volume, int brickSize,
                                                    int threads, const util::Progress& progress) {
  if (!volume) throw util::Error("<engine>", "volume", "no volume given");
  EngineOptions o;
  o.brickSize = brickSize;
  o.validate();  // the brick size's rules are the engine's
  util::Timer t;
  util::ThreadPool pool(threads);
  auto p = std::make_shared<PreparedVolume>();
  p->bricked = std::make_shared<const volume::BrickedVolume>(*volume, brickSize, pool, progress);
  p->volume = std::move(volume);
  p->brickSize = brickSize;
  p->brickingMs = t.ms();
  return p;
}

}  // namespace tessera::render
