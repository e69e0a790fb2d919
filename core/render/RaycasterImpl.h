// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::Raycaster::Impl - the engine's state between frames (private to Raycaster.cpp, which
// holds the public calls, and RaycasterFrame.cpp, which renders a frame): the volume with its bricks,
// other components and mask, the classification under the transfer functions, the per-worker and
// per-frame buffers, and how each of them is rebuilt when what it depends on changes.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <vector>

#include "core/render/BlockOrder.h"
#include "core/render/BrickClass.h"
#include "core/render/CellCache.h"
#include "core/render/Classification.h"
#include "core/render/Components.h"
#include "core/render/EntryPointBuffer.h"
#include "core/render/KernelParams.h"
#include "core/render/Raycaster.h"
#include "core/render/RenderContract.h"
#include "core/util/LargeBuffer.h"
#include "core/util/ThreadPool.h"
#include "core/util/Timer.h"
#include "core/volume/BrickedVolume.h"

namespace tessera::render {

struct Raycaster::Impl {
  EngineOptions options;
  Isa isa = Isa::Scalar;  // options.isa resolved (TESSERA_ISA, CPU)
  std::unique_ptr<util::ThreadPool> pool;
  std::shared_ptr<const volume::Volume> volume;
  std::shared_ptr<const volume::BrickedVolume> bricked;  // shared with a PreparedVolume it came from
  transfer::TransferFunction tf;
  Components components;  // the volume's other components (Components.h)
  std::vector<std::shared_ptr<const volume::BrickedVolume>> componentBricks;  // bricked like `bricked`
  std::shared_ptr<const volume::BrickedVolume> maskBricks;  // binary: 0 / 1 bytes; labels: uint16; bricked like `bricked`
  std::map<int, transfer::TransferFunction> labelTfs;      // a label map's functions (setLabelTransferFunctions)
  double labelBlend = 1.0;
  std::vector<std::unique_ptr<Classification>> labelClasses;  // of labelTfs, in order
  std::vector<const transfer::TransferTable*> labelTables;    // indexed by label, null where it has none
  std::unique_ptr<transfer::TransferTable> colourTable;             // MappedColour: tf over component 0's bins
  std::vector<transfer::TransferFunction> componentTfs;  // independent components 1, 2, ... (setTransferFunctions)
  std::vector<double> weights;                           // of components 0, 1, ... (setTransferFunctions)
  std::vector<std::unique_ptr<Classification>> componentClasses;  // independent components 1, 2, ...
  std::vector<std::uint8_t> combinedBrickClass, combinedLeafClass;  // several functions at once (combineClasses)
  std::vector<KernelParams> componentParams;     // independent components 1, 2, ...: this frame's views
  std::unique_ptr<Classification> classes;  // of `bricked` under `tf`; made on the first frame after a change
  CellCache cells;
  std::vector<WorkerState> workers;
  std::vector<RayState, util::HugePageAllocator<RayState>> rays;
  std::vector<RayLight, util::HugePageAllocator<RayLight>> rayLights;  // per ray, when shading
  std::vector<KernelLight> lights;                                      // View::lighting, this frame
  std::vector<std::uint8_t> traced;  // per ray: 1 when it has a state in `rays` this frame
  std::vector<std::vector<std::uint32_t>> queues;
  EntryPointBuffer entry;
  BlockOrder order;
  std::vector<float> specularPow;
  double specularPowFor = -1.0;
  FrameStats stats;
  double brickingMs = 0.0, classificationMs = 0.0;

  // The frame's lights in world space, colours scaled by the material (KernelParams).
  void setLights(KernelParams& P, const Shading& shading, const View& view) {
    const Lighting& lighting = view.lighting;
    P.ambient = glm::vec3(shading.ambient * lighting.ambient);
    P.twoSided = lighting.twoSided;
    lights.clear();
    for (const Light& l : lighting.lights) {
      KernelLight k;
      k.diffuse = glm::vec3(shading.diffuse * l.diffuse);
      k.specular = glm::vec3(shading.specular * l.specular);
      switch (l.kind) {
        case LightKind::Headlight:
          k.direction = glm::vec3(glm::normalize(view.camera.position - view.camera.focalPoint));
          break;
        case LightKind::Directional: k.direction = glm::vec3(glm::normalize(l.direction)); break;
        case LightKind::Positional:
          k.positional = true;
          k.direction = glm::vec3(glm::normalize(l.direction));
          k.position = glm::vec3(l.position);
          k.attenuation = glm::vec3(l.attenuation);
          k.spot = l.coneAngle < 90.0;
          k.cosCone = float(std::cos(glm::radians(l.coneAngle)));
          k.exponent = float(l.exponent);
          break;
      }
      lights.push_back(k);
    }
    P.lights = lights.data();
    P.lightCount = int(lights.size());
    auto grey = [](const glm::vec3& c) { return c.x == c.y && c.y == c.z; };
    P.oneGreyLight = lights.size() == 1 && !lights[0].positional && grey(lights[0].diffuse) &&
                     grey(lights[0].specular) && grey(P.ambient);
  }

  void ensurePool() {
    const int n = options.threads <= 0 ? util::ThreadPool::hardwareThreads() : options.threads;
    if (!pool || pool->size() != n) pool = std::make_unique<util::ThreadPool>(n);
    workers.resize(pool->size());
  }

  // Bricks the volume, its other components and its mask (as 0 / 1 bytes), each with its share of the
  // progress; commits only when all are built, so a failed or cancelled build keeps the previous volume
  // whole.
  void rebrick(const std::shared_ptr<const volume::Volume>& v, const Components& c, const util::Progress& progress) {
    util::Timer t;
    const double parts = double(1 + c.volumes.size() + (c.mask ? 1 : 0));
    auto share = [&](std::size_t i) {
      return progress ? util::Progress([&progress, i, parts](double p) { return progress((double(i) + p) / parts); })
                      : util::Progress();
    };
    auto b = std::make_shared<const volume::BrickedVolume>(*v, options.brickSize, *pool, share(0));
    std::vector<std::shared_ptr<const volume::BrickedVolume>> built;
    for (std::size_t i = 0; i < c.volumes.size(); ++i)
      built.push_back(std::make_shared<const volume::BrickedVolume>(*c.volumes[i], options.brickSize, *pool, share(i + 1)));
    std::shared_ptr<const volume::BrickedVolume> maskBuilt;
    if (c.mask) {
      const bool labels = c.maskKind == Components::MaskKind::Labels;
      volume::Volume m(labels ? volume::VoxelType::UInt16 : volume::VoxelType::UInt8, c.mask->geometry(),
                       volume::Volume::Uninitialized{});
      volume::dispatchVoxelType(c.mask->type(), [&](auto tag) {
        using M = decltype(tag);
        const M* in = c.mask->data<M>();
        if (labels) {  // truncated, clamped to [0, 65535]; NaN: 0
          std::uint16_t* out = m.data<std::uint16_t>();
          for (std::size_t i = 0; i < m.voxelCount(); ++i)
            out[i] = in[i] >= M(1) ? std::uint16_t(std::min(double(in[i]), 65535.0)) : std::uint16_t(0);
        } else {  // inside: > 0; NaN: outside
          std::uint8_t* out = m.data<std::uint8_t>();
          for (std::size_t i = 0; i < m.voxelCount(); ++i) out[i] = in[i] > M(0) ? 1 : 0;
        }
      });
      m.updateRange();
      maskBuilt = std::make_shared<const volume::BrickedVolume>(m, options.brickSize, *pool, share(parts - 1));
    }
    commit(v, std::move(b), t.ms());
    components = c;
    componentBricks = std::move(built);
    maskBricks = std::move(maskBuilt);
  }

  void commit(const std::shared_ptr<const volume::Volume>& v, std::shared_ptr<const volume::BrickedVolume> b,
              double ms) {
    components = Components();
    componentBricks.clear();
    maskBricks.reset();
    colourTable.reset();
    bricked = std::move(b);
    volume = v;
    brickingMs = ms;
    cells.reset(bricked->layout().brickCount(), options.brickSize);
    queues.assign(bricked->layout().brickCount() * workers.size(), {});
    order = BlockOrder();
    classes.reset();
  }

  double weight(std::size_t component) const { return component < weights.size() ? weights[component] : 1.0; }
  bool labelMap() const { return maskBricks && components.maskKind == Components::MaskKind::Labels; }

  // The brick and leaf classes under several functions at once: transparent where all are (a leaf at
  // the deepest of their transparent-node levels: that node is transparent under every one), mixed
  // elsewhere (no "visible": cell tests are one function's and are off then). None counted: all
  // transparent.
  void combineClasses(const std::vector<const Classification*>& counted) {
    combinedBrickClass.assign(classes->brickClasses().size(), kBrickTransparent);
    combinedLeafClass.assign(classes->leafClasses().size(), kLeafTransparent);
    for (std::size_t k = 0; k < counted.size(); ++k) {
      const std::vector<std::uint8_t>& bc = counted[k]->brickClasses();
      const std::vector<std::uint8_t>& lc = counted[k]->leafClasses();
      for (std::size_t b = 0; b < bc.size(); ++b)
        if (bc[b] != kBrickTransparent) combinedBrickClass[b] = kBrickMixed;
      for (std::size_t l = 0; l < lc.size(); ++l) {
        std::uint8_t& out = combinedLeafClass[l];
        if (lc[l] < kLeafTransparent || out < kLeafTransparent) out = kLeafMixed;
        else out = std::max(out, lc[l]);
      }
    }
  }

  void classify() {
    if (components.mode == ComponentMode::MappedColour)
      colourTable = std::make_unique<transfer::TransferTable>(tf, componentBricks[0]->bins());
    classes = std::make_unique<Classification>(*bricked, tf);
    componentClasses.clear();
    combinedBrickClass.clear();
    labelClasses.clear();
    labelTables.clear();
    // Several functions at once (a label map's, independent components'): a brick or an octree node is
    // skipped only where every function that counts is transparent.
    std::vector<const Classification*> counted;
    if (labelMap() && labelBlend > 0.0) {
      counted.push_back(classes.get());
      for (const auto& [label, ltf] : labelTfs) {
        labelClasses.push_back(std::make_unique<Classification>(*bricked, ltf));
        if (labelTables.size() <= std::size_t(label)) labelTables.resize(std::size_t(label) + 1, nullptr);
        labelTables[std::size_t(label)] = &labelClasses.back()->table();
        counted.push_back(labelClasses.back().get());
      }
    }
    if (components.mode == ComponentMode::Independent) {
      for (std::size_t i = 0; i <= componentBricks.size(); ++i) {
        if (i > 0)
          componentClasses.push_back(std::make_unique<Classification>(
              *componentBricks[i - 1], i - 1 < componentTfs.size() ? componentTfs[i - 1] : tf));
        if (weight(i) > 0.0) counted.push_back(i == 0 ? classes.get() : componentClasses.back().get());
      }
    }
    if (!labelClasses.empty() || components.mode == ComponentMode::Independent) combineClasses(counted);
    cells.invalidate();
    classificationMs = classes->ms();
  }

  const float* specularTable(double power) {
    if (power != specularPowFor) {
      specularPow.resize(1025);
      for (int i = 0; i <= 1024; ++i) specularPow[i] = float(std::pow(i / 1024.0, power));
      specularPowFor = power;
    }
    return specularPow.data();
  }

  Image render(const Appearance& ap, const View& view, const AbortCheck& abort);
};

}  // namespace tessera::render
