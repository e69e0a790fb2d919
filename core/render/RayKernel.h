// SPDX-License-Identifier: MIT
#pragma once
// tessera::render - the hot loop: marching the rays queued at one brick (seed 000's ProcessRay).
//
// The scalar kernel: marchBrick walks each queued ray through the brick and calls, per sample, the
// named stages of RayStages.h in kernel order (OSPRay keeps its ray march in one place too): the ray's
// run inside the brick (exitBrick, once per ray and brick), traversal skips (octree node, cell
// invisibility), reconstruction through the 8-neighbourhood lookup table (reconstruct), classification
// through the transfer table (classify), gradient through the 26-neighbourhood table and the gradient
// cache, gradient opacity and shading with the contract's correctOpacity / shadeColor (gradientStage),
// and one integrator per blend mode (composite with early termination there; extreme, average and the
// rest here); samples with several components or a mask take ComponentStages.h's stages. The packet
// kernels (PacketKernel.cpp) run the same stages on 8 or 16 rays in the same order. It is a template
// over voxel type x interpolation x "needs a gradient" x blend mode, instantiated once per combination
// and chosen by one switch per frame (RaycasterFrame.cpp); there is no virtual call or std::function
// per sample. Kernels read flat views (KernelParams.h) filled once per frame.
//
// Exactness: a sample's position is origin + n * step with origin fixed per ray, so every
// skipping mechanism (entry points, transparent bricks, invisible cells) changes only where work
// starts, never which positions are sampled or how they are computed; a skipped sample is one whose
// opacity is provably zero, and compositing a zero-opacity sample changes nothing. Determinism: each
// ray's arithmetic is independent of which worker or in which order rays are processed.

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/render/ComponentStages.h"
#include "core/render/KernelParams.h"
#include "core/render/RayStages.h"
#include "core/util/Check.h"

namespace tessera::render {
namespace kernel {

// The integrators of the other blend modes (composite is in RayStages.h).
template <BlendMode Mode>
inline void extreme(const KernelParams& P, RayState& r, std::int64_t n, float s) {
  const bool better = Mode == BlendMode::Maximum ? s > r.acc.extreme : s < r.acc.extreme;
  if (r.acc.count == 0 || better) {
    r.acc.extreme = s;
    r.depth = depthOf(P, r, n);
    r.extremeSample = std::int32_t(n);
  }
  r.acc.count = 1;
}
inline bool inAverageRange(const KernelParams& P, float s) { return s >= P.averageLow && s <= P.averageHigh; }
inline void average(const KernelParams& P, RayState& r, std::int64_t n, float s) {
  if (!inAverageRange(P, s)) return;
  if (r.acc.count == 0) r.depth = depthOf(P, r, n);
  r.acc.sum += double(s);
  ++r.acc.count;
}
// Additive and opacity-weighted average: opacity (uncorrected) times the normalised scalar.
inline float opacityWeighted(const KernelParams& P, float s) {
  return classify(P, s, true).a * normalisedScalar(s, P.rangeLow, P.rangeHigh);
}
inline void additive(const KernelParams& P, RayState& r, std::int64_t n, float s) {
  const float w = opacityWeighted(P, s);
  if (!(w > 0.0f)) return;
  if (r.depth == std::numeric_limits<float>::infinity()) r.depth = depthOf(P, r, n);
  r.acc.sum += double(w * P.stepOverUnit);
}
inline void weightedAverage(const KernelParams& P, RayState& r, std::int64_t n, float s) {
  if (!inAverageRange(P, s)) return;
  if (r.acc.count == 0) r.depth = depthOf(P, r, n);
  r.acc.sum += double(opacityWeighted(P, s));
  ++r.acc.count;
}
// Isosurface: the iso values crossed since the ray's previous sample, in the order the ray meets them,
// each classified at its value (raw opacity), shaded by `shade` (the gradient at sample n) and
// composited. Returns true when the ray terminates.
template <typename Shade>
inline bool isosurface(const KernelParams& P, RayState& r, std::int64_t n, float s, Shade&& shade) {
  const float prev = r.previous;
  r.previous = s;
  if (std::isnan(prev) || prev == s) return false;
  const float lo = std::min(prev, s), hi = std::max(prev, s);
  // isoCrossed(prev, s, v) holds exactly for v in (lo, hi].
  const float* first = std::upper_bound(P.isoValues, P.isoValues + P.isoCount, lo);
  const float* last = std::upper_bound(first, P.isoValues + P.isoCount, hi);
  if (first == last) return false;
  const bool ascending = s > prev;
  for (std::ptrdiff_t k = 0, count = last - first; k < count; ++k) {
    const float v = ascending ? first[k] : last[-1 - k];
    TESSERA_DCHECK(isoCrossed(prev, s, v));
    Classified c = classify(P, v, true);
    shade(c);
    if (composite(P, r, n, c)) return true;
  }
  return false;
}

}  // namespace kernel

// Marches the rays of one visit (BrickVisit) until each leaves the brick or ends; rays leaving are
// routed to their next brick in this worker's queues. The caller clears the brick's queues. Per ray: its run [n, end) in the
// brick (exitBrick, once); per sample: position and cell, traversal skips (octree node, invisible
// cell), corner fetch (once per cell), then the stages above.
template <typename T, bool Linear, bool Gradient, BlendMode Mode, typename Estimator = CentralDifferences>
void marchBrick(const KernelParams& P, WorkerState& W, const BrickVisit& visit, int w) {
  using namespace kernel;
  const std::size_t b = visit.brick;
  const T* data = static_cast<const T*>(P.data);
  const glm::ivec3 bc = P.layout->brickCoord(b);
  const glm::ivec3 brickOrigin = bc << P.shift;
  // Transparent bricks are only visited with skipping off; fully visible ones need no tests at all.
  // Composite and additive skip what is transparent: a zero-opacity sample adds nothing to either.
  constexpr bool skipsTransparent = Mode == BlendMode::Composite || Mode == BlendMode::Additive;
  // (Independent components and label maps read classes combined over their functions.)
  const bool nodeSkipping = skipsTransparent && P.brickSkipping && P.brickClass[b] == kBrickMixed;
  const bool cellTests = skipsTransparent && P.cellCache && P.brickClass[b] != kBrickVisible;
  const bool cellOrNodeTests = nodeSkipping || cellTests;
  const std::uint8_t* leafClass = P.leafClass + b * std::size_t(P.leafSide * P.leafSide * P.leafSide);
  const std::size_t brickBase = b * P.brickVoxels;
  const int B = P.brickSize;
  const std::uint64_t* cellBits = nullptr;
  std::uint64_t* cellBitsW = nullptr;
  if (cellTests) cellBits = P.cells->read(b);
  if (Gradient && P.gradientCache) {
    W.gradients.beginBrick();
    for (int c = 0; c < P.independentCount; ++c) W.componentGradients[c].beginBrick();
  }
  ++W.counters.brickVisits;

  std::size_t position = 0;  // of the queue entry in the brick's queues taken in worker order
  for (int qw = 0; qw < P.workers && position < visit.end; ++qw) {
    const std::vector<std::uint32_t>& queue = P.queues[std::size_t(qw) * P.brickCount + b];
    const std::size_t first = position;
    position += queue.size();
    if (position <= visit.begin) continue;
    const std::size_t from = visit.begin > first ? visit.begin - first : 0;
    const std::size_t to = std::min(queue.size(), visit.end - first);
    for (std::size_t qi = from; qi < to; ++qi) {
      const std::uint32_t id = queue[qi];
      RayState& r = P.rays[id];
      ++W.counters.rayPasses;
      const RayLight light = P.rayLights ? P.rayLights[id] : RayLight{};  // only when shading
      int lastCell = -1;  // cell whose invisibility was last decided
      bool lastInvisible = false;
      int lastLeaf = -1;  // octree leaf last entered, and its class
      std::uint8_t leafCls = kLeafMixed;
      int loadedCell = -1;  // cell whose corner values (and gradients) are loaded: consecutive samples
      bool gradientsLoaded = false;  // of a ray often share a cell, so they share the fetches
      float v[8] = {};
      glm::vec3 g[8]{};
      ComponentCorners corners;                            // independent components only
      const std::array<std::ptrdiff_t, 8>* off = nullptr;  // the loaded cell's corner offsets
      std::int64_t n = r.n;
      bool terminated = false;
      // The ray's run inside this brick, [n, end), found once with the kernel's own position
      // arithmetic: no sample needs a brick test.
      const std::int64_t end = exitBrick(P, r, n, b);
      TESSERA_DCHECK(end > n);
      for (; n < end; ++n) {
        // Position and cell; a sample in a cropped-away region is not taken.
        const glm::vec3 p = samplePosition(P, r, n);
        if (P.cropRegions && !cropKeeps(P.cropFlags, p, P.cropMin, P.cropMax)) continue;
        auto position = [&p] { return p; };  // positional lights
        const glm::ivec3 base = cellBase(P, p);
        TESSERA_DCHECK((base >> P.shift) == bc);
        const glm::ivec3 local = base & P.mask;
        const int cell = local.x + B * (local.y + B * local.z);
        // Traversal skips (composite): the octree leaf holding the cell, classified once per leaf the
        // ray enters - transparent leaves are jumped over with their largest transparent ancestor,
        // fully visible ones need no cell test - then the cell invisibility bit.
        bool newCell = false;
        if constexpr (skipsTransparent) {
          if (cellOrNodeTests && cell != lastCell) {
            lastCell = cell;
            lastInvisible = false;
            const glm::ivec3 lx = local >> P.leafShift;
            const int leaf = lx.x + P.leafSide * (lx.y + P.leafSide * lx.z);
            if (leaf != lastLeaf) {
              lastLeaf = leaf;
              leafCls = leafClass[leaf];
            }
            if (nodeSkipping && leafCls >= kLeafTransparent) {
              glm::ivec3 lo, hi;
              transparentNode(P, brickOrigin, local, leafCls, lo, hi);
              const std::int64_t m = exitRegion(P, r, n, lo, hi);
              W.counters.skippedByNode += std::uint64_t(m - n);
              ++W.counters.nodeJumps;
              lastCell = lastLeaf = -1;
              n = m - 1;  // the loop's ++n lands on m
              continue;
            }
            if (cellTests && leafCls != kLeafVisible) {
              lastInvisible = cellBits && CellCache::test(cellBits, cell);
              if (lastInvisible) {
                ++W.counters.skippedByCellCache;
                continue;
              }
              newCell = true;
            }
          } else if (lastInvisible) {
            ++W.counters.skippedByCellCache;
            continue;
          }
        }
        // Corner fetch through the 8-neighbourhood table, once per cell.
        const std::size_t cellAddress = brickBase + std::size_t(cell);
        if (cell != loadedCell) {
          off = &P.layout->cellOffsets(volume::BrickLayout::cellCase(local.x, local.y, local.z, P.mask));
          for (int c = 0; c < 8; ++c) v[c] = float(data[cellAddress + (*off)[c]]);
          loadedCell = cell;
          gradientsLoaded = false;
          corners.newCell();
        }
        // A cell entered for the first time: the exact invisibility test (opacity zero over the
        // interval of its 8 corners), remembered in the cell cache.
        if constexpr (skipsTransparent) {
          if (newCell) {
            float lo = v[0], hi = v[0];
            for (int c = 1; c < 8; ++c) {
              lo = std::min(lo, v[c]);
              hi = std::max(hi, v[c]);
            }
            if (cellTransparent(P, lo, hi)) {
              if (!visit.shared) {
                if (!cellBitsW) cellBits = cellBitsW = P.cells->write(b);
                CellCache::set(cellBitsW, cell);
                ++W.counters.cellsMarkedInvisible;
              }
              ++W.counters.skippedByCellCache;
              lastInvisible = true;
              continue;
            }
          }
        }
        const glm::vec3 f = p - glm::vec3(base);
        // The mask: a sample whose nearest voxel is outside it is not taken.
        if (P.maskData && !P.maskData[cellAddress + (*off)[nearestCorner(f)]]) continue;
        int nearest = 0;
        const float s = reconstruct<Linear>(v, f, nearest);
        ++W.counters.samples;

        // The sample's world-space gradient (kernels with Gradient only).
        auto sampleGradient = [&]() {
          glm::vec3 gi;
          if constexpr (Linear) {
            if (!gradientsLoaded) {
              cellGradients<Estimator>(P, W, data, cellAddress, *off, base, local, g);
              gradientsLoaded = true;
            }
            gi = trilinearBlend(g, f);
          } else {
            gi = cornerGradient<Estimator>(P, W, data, cellAddress, *off, base, local, nearest);
          }
          return toWorld(P.gradientToWorld, gi);
        };

        if constexpr (Mode == BlendMode::Maximum || Mode == BlendMode::Minimum) {
          extreme<Mode>(P, r, n, s);
        } else if constexpr (Mode == BlendMode::Average) {
          average(P, r, n, s);
        } else if constexpr (Mode == BlendMode::Additive) {
          additive(P, r, n, s);
        } else if constexpr (Mode == BlendMode::OpacityWeightedAverage) {
          weightedAverage(P, r, n, s);
        } else if constexpr (Mode == BlendMode::Isosurface) {
          bool haveGradient = false;
          glm::vec3 gw(0.0f);
          const bool ended = isosurface(P, r, n, s, [&](Classified& c) {
            if (P.componentMode != ComponentMode::Single) componentColour<T, Linear>(P, cellAddress, *off, f, c.rgb);
            if constexpr (Gradient) {
              if (!haveGradient) {
                gw = sampleGradient();
                haveGradient = true;
                ++W.counters.samplesShaded;
              }
              shadeStage(P, light, gw, gw.x * gw.x + gw.y * gw.y + gw.z * gw.z, c, position);
            }
          });
          if (ended) {
            terminated = true;
            ++W.counters.raysTerminatedEarly;
            break;
          }
        } else if (P.labelData) {
          Classified c;
          if (!labelledSample<Gradient>(P, light, s, sampleGradient, cellAddress, *off, f, position, c)) continue;
          if constexpr (Gradient) ++W.counters.samplesShaded;
          if (kernel::composite(P, r, n, c)) {
            terminated = true;
            ++W.counters.raysTerminatedEarly;
            break;
          }
        } else if (P.independentCount > 0) {
          float rgba[4];
          if (!independentSample<T, Linear, Gradient, Estimator>(
                  P, W, light, s, sampleGradient, corners, cellAddress, *off, base, local, f, position, rgba))
            continue;
          if (compositePremultiplied(P, r, n, rgba)) {
            terminated = true;
            ++W.counters.raysTerminatedEarly;
            break;
          }
        } else {
          Classified c = classify(P, s, Gradient && P.gradientOpacity);
          if (!(c.a > 0.0f)) continue;
          if (P.componentMode != ComponentMode::Single) componentColour<T, Linear>(P, cellAddress, *off, f, c.rgb);
          if constexpr (Gradient) {
            ++W.counters.samplesShaded;
            if (!gradientStage(P, light, sampleGradient(), c, position)) continue;
          }
          if (kernel::composite(P, r, n, c)) {
            terminated = true;
            ++W.counters.raysTerminatedEarly;
            break;
          }
        }
      }
      r.n = std::int32_t(n);
      if (terminated || n > r.nLast) continue;
      route(P, W, id, brickOf(P, cellBase(P, samplePosition(P, r, n))), w);
    }
  }
}

}  // namespace tessera::render
