// SPDX-License-Identifier: MIT
#include "core/render/Raycaster.h"

#include <cmath>
#include <string>

#include "core/render/PreparedVolume.h"
#include "core/render/RaycasterImpl.h"
#include "core/util/Error.h"

namespace tessera::render {

Raycaster::Raycaster(const EngineOptions& options) : impl_(std::make_unique<Impl>()) { setOptions(options); }
Raycaster::~Raycaster() = default;

void Raycaster::setOptions(const EngineOptions& options) {
  options.validate();
  const bool rebrick = options.brickSize != impl_->options.brickSize;
  impl_->isa = resolveIsa(options.isa);
  impl_->options = options;
  impl_->ensurePool();
  if (impl_->volume && (rebrick || impl_->queues.size() != impl_->bricked->layout().brickCount() * impl_->workers.size())) {
    if (rebrick) impl_->rebrick(impl_->volume, Components(impl_->components), {});
    impl_->queues.assign(impl_->bricked->layout().brickCount() * impl_->workers.size(), {});
  }
}
const EngineOptions& Raycaster::options() const { return impl_->options; }

void Raycaster::setVolume(std::shared_ptr<const volume::Volume> volume, const util::Progress& progress) {
  if (!volume) throw util::Error("<engine>", "volume", "no volume given");
  impl_->rebrick(volume, {}, progress);
}

void Raycaster::setVolume(std::shared_ptr<const volume::Volume> volume, const Components& colour,
                          const util::Progress& progress) {
  if (!volume) throw util::Error("<engine>", "volume", "no volume given");
  colour.validate(*volume);
  impl_->rebrick(volume, colour, progress);
}

void Raycaster::setVolume(std::shared_ptr<const PreparedVolume> prepared, std::shared_ptr<const volume::Volume> placed) {
  if (!prepared || !prepared->volume || !prepared->bricked)
    throw util::Error("<engine>", "volume", "no prepared volume given");
  if (placed && !prepared->sharesVoxels(*placed))
    throw util::Error("<engine>", "volume", "the prepared bricks hold other voxels than the volume given");
  const std::shared_ptr<const volume::Volume> v = placed ? std::move(placed) : prepared->volume;
  if (prepared->brickSize != impl_->options.brickSize) {
    impl_->rebrick(v, {}, {});
    return;
  }
  impl_->commit(v, prepared->bricked, prepared->brickingMs);
}

void Raycaster::setTransferFunction(const transfer::TransferFunction& tf) { setTransferFunctions({tf}, {}); }

void Raycaster::setTransferFunctions(const std::vector<transfer::TransferFunction>& tfs,
                                     const std::vector<double>& weights) {
  if (tfs.empty()) throw util::Error("<engine>", "transfer functions", "none given");
  for (const transfer::TransferFunction& tf : tfs) tf.validate();
  for (double w : weights)
    if (!std::isfinite(w) || w < 0.0)
      throw util::Error("<engine>", "component weights", "must be finite and >= 0, got " + std::to_string(w));
  impl_->tf = tfs[0];
  impl_->componentTfs.assign(tfs.begin() + 1, tfs.end());
  impl_->weights = weights;
  impl_->classes.reset();
  if (impl_->bricked) impl_->classify();
}

void Raycaster::setLabelTransferFunctions(const std::map<int, transfer::TransferFunction>& labels, double blendFactor) {
  if (!(blendFactor >= 0.0 && blendFactor <= 1.0))
    throw util::Error("<engine>", "label blend factor", "must lie in [0, 1], got " + std::to_string(blendFactor));
  for (const auto& [label, tf] : labels) {
    if (label < 1 || label > 65535)
      throw util::Error("<engine>", "label transfer functions", "labels lie in [1, 65535], got " + std::to_string(label));
    tf.validate();
  }
  impl_->labelTfs = labels;
  impl_->labelBlend = blendFactor;
  impl_->classes.reset();  // classified by the next setTransferFunction(s) or render
}

const FrameStats& Raycaster::lastStats() const { return impl_->stats; }
double Raycaster::lastBrickingMs() const { return impl_->brickingMs; }
double Raycaster::lastClassificationMs() const { return impl_->classificationMs; }

double MemoryStats::accelerationFraction() const {
  if (volumeBytes == 0) return 0.0;
  const std::size_t padding = brickBytes > volumeBytes ? brickBytes - volumeBytes : 0;
  return double(padding + octreeBytes + cellCacheBytes + gradientCacheBytes) / double(volumeBytes);
}

MemoryStats Raycaster::memory() const {
  MemoryStats m;
  const Impl& I = *impl_;
  if (I.volume) m.volumeBytes = I.volume->byteSize();
  if (I.bricked) {
    m.brickBytes = I.bricked->byteSize();
    for (const auto& c : I.componentBricks) m.brickBytes += c->byteSize();
    if (I.maskBricks) m.brickBytes += I.maskBricks->byteSize();
    m.octreeBytes = I.bricked->octree().byteSize() + (I.classes ? I.classes->byteSize() : 0) +
                    2 * I.bricked->brickMin().size() * sizeof(float);
    for (const auto& c : I.componentClasses) m.octreeBytes += c->byteSize();
    for (const auto& c : I.labelClasses) m.octreeBytes += c->byteSize();
  }
  m.cellCacheBytes = I.cells.byteSize();
  for (const auto& w : I.workers) {
    m.gradientCacheBytes += w.gradients.byteSize() + w.grid.byteSize();
    for (const GradientCache& c : w.componentGradients) m.gradientCacheBytes += c.byteSize();
  }
  m.frameBytes = I.rays.capacity() * sizeof(RayState) + I.rayLights.capacity() * sizeof(RayLight) + I.traced.capacity() +
                 I.entry.byteSize();
  for (const auto& q : I.queues) m.frameBytes += q.capacity() * sizeof(std::uint32_t);
  return m;
}

Image Raycaster::render(const Appearance& ap, const View& view, const AbortCheck& abort) {
  return impl_->render(ap, view, abort);
}

}  // namespace tessera::render
