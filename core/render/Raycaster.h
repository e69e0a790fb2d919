// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::Raycaster - the engine's front door (seed 000's bricked raycaster).
//
// Resources are rebuilt only when what they depend on changes (Inviwo's initializeResources /
// process split):
//   setVolume()            bricking + min-max octrees (once per volume or brick size);
//   setTransferFunction()  classification tables, octree node classification, cell-cache reset;
//   render()               one frame: ray setup, entry-point buffer, block-wise traversal on the
//                          persistent worker threads, premultiplied RGBA + depth.
// Settings are validated where they are committed (util::Error); the kernels assume valid input.
// Not thread-safe: one thread drives a Raycaster; it uses its own workers inside render().
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "core/render/Components.h"
#include "core/render/FrameStats.h"
#include "core/util/Progress.h"
#include "core/render/Image.h"
#include "core/render/RenderSettings.h"
#include "core/transfer/TransferFunction.h"
#include "core/volume/Volume.h"

namespace tessera::render {

struct PreparedVolume;

// Progress in [0, 1] for long work (bricking), called on the thread that called setVolume; return
// false to cancel (setVolume then throws
// util::Error("cancelled") and keeps the previous volume).
// Polled between block lists during render(); returning true stops the frame early: the image is then
// incomplete and lastStats().aborted is set (a GUI drops it and renders again).
using AbortCheck = std::function<bool()>;

struct MemoryStats {
  std::size_t volumeBytes = 0;       // the linear source volume
  std::size_t brickBytes = 0;        // bricked copy including padding
  std::size_t octreeBytes = 0;       // min-max octrees + node classification
  std::size_t cellCacheBytes = 0;    // cell invisibility bits
  std::size_t gradientCacheBytes = 0;  // per-worker gradient caches
  std::size_t frameBytes = 0;        // ray states, queues, entry-point buffer
  // Acceleration structures (padding + octrees + cell cache + gradient caches) over the volume's bytes.
  double accelerationFraction() const;
};

class Raycaster {
 public:
  explicit Raycaster(const EngineOptions& options = {});
  ~Raycaster();
  Raycaster(const Raycaster&) = delete;
  Raycaster& operator=(const Raycaster&) = delete;

  // A brick-size change rebricks on the next render; other options take effect immediately.
  void setOptions(const EngineOptions& options);
  const EngineOptions& options() const;

  void setVolume(std::shared_ptr<const volume::Volume> volume, const util::Progress& progress = {});
  // A volume with other components (Components.h, validated against it): bricks the volume and the
  // components (progress over all of them; a failure or cancel keeps the previous volume whole). Every
  // other setVolume renders one component. With components the scalar kernel runs on every ISA
  // (FrameStats::isa says so).
  void setVolume(std::shared_ptr<const volume::Volume> volume, const Components& components,
                 const util::Progress& progress = {});
  // A volume bricked ahead of time (PreparedVolume.h): no bricking here when its brick size is this
  // engine's (otherwise it is rebricked, as setVolume above). `placed`, when given, is what to render:
  // the same voxels (PreparedVolume::sharesVoxels; util::Error otherwise) with their own placement -
  // the GUI bricks the volume as its VTK view sees it (spacing only) and exports it placed in the
  // patient's space from the same bricks.
  void setVolume(std::shared_ptr<const PreparedVolume> prepared, std::shared_ptr<const volume::Volume> placed = nullptr);
  void setTransferFunction(const transfer::TransferFunction& tf);
  // Independent components (Components.h): one function per component in component order (a component
  // without one takes component 0's) and the components' weights (vtkVolumeProperty::SetComponentWeight;
  // finite, >= 0; a component without one weighs 1). setTransferFunction(tf) is setTransferFunctions({tf}, {}).
  void setTransferFunctions(const std::vector<transfer::TransferFunction>& tfs, const std::vector<double>& weights);
  // A label-map mask's functions (Components.h): per label (1 to 65535) its transfer function, and the
  // blend factor f in [0, 1] (vtkGPUVolumeRayCastMapper's MaskBlendFactor; 0: labels change nothing).
  // Classified with the next setTransferFunction(s) or render, not here (callers set both together).
  void setLabelTransferFunctions(const std::map<int, transfer::TransferFunction>& labels, double blendFactor);

  Image render(const Appearance& appearance, const View& view, const AbortCheck& abort = {});

  const FrameStats& lastStats() const;
  MemoryStats memory() const;
  // Milliseconds spent in the last setVolume (bricking + octrees) and setTransferFunction.
  double lastBrickingMs() const;
  double lastClassificationMs() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tessera::render
