// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::kernel - the stages of a sample with several components or a mask (RenderContract.h:
// "colour from components", "independent components", "masks"), on top of RayStages.h: colour from
// dependent components, a label map's sample, independent components combined, premultiplied
// compositing. The packet kernels mirror the colour and independent stages (PacketKernel.cpp).

#include <array>
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "core/render/KernelParams.h"
#include "core/render/RayStages.h"
#include "core/render/RenderContract.h"
#include "core/util/Inline.h"

namespace tessera::render {
namespace kernel {

// Colour from components (RenderContract.h): the colour components' corners of the loaded cell
// (the same addresses in their bricks) reconstructed with the scalar's weights, then the colour
// function at component 0 (MappedComponent, the colour table read as classify reads its own) or the
// three channels (DirectRgb).
template <typename T, bool Linear>
inline void componentColour(const KernelParams& P, std::size_t cellAddress,
                            const std::array<std::ptrdiff_t, 8>& off, const glm::vec3& f, float rgb[3]) {
  float channel[3];
  const int channels = P.componentMode == ComponentMode::DirectRgb ? 3 : 1;
  for (int k = 0; k < channels; ++k) {
    const T* data = static_cast<const T*>(P.colourData[k]);
    float v[8];
    for (int c = 0; c < 8; ++c) v[c] = float(data[cellAddress + off[c]]);
    int nearest = 0;
    channel[k] = reconstruct<Linear>(v, f, nearest);
  }
  if (P.componentMode == ComponentMode::DirectRgb) {
    for (int k = 0; k < 3; ++k) rgb[k] = rgbChannel(channel[k], P.rgbScale[k], P.rgbOffset[k]);
    return;
  }
  const Classified c = classifyIn(*P.colourTable, P.colourBins, channel[0], false);
  for (int k = 0; k < 3; ++k) rgb[k] = c.rgb[k];
}
// The same at sample n of ray r, addressed from scratch (the finish pass: a maximum's colour).
template <typename T, bool Linear>
inline void colourAtSample(const KernelParams& P, const RayState& r, std::int64_t n, float rgb[3]) {
  const glm::vec3 p = samplePosition(P, r, n);
  const glm::ivec3 base = cellBase(P, p);
  const glm::ivec3 local = base & P.mask;
  const std::size_t cellAddress = brickOf(P, base) * P.brickVoxels +
                                  std::size_t(local.x + P.brickSize * (local.y + P.brickSize * local.z));
  const auto& off = P.layout->cellOffsets(volume::BrickLayout::cellCase(local.x, local.y, local.z, P.mask));
  componentColour<T, Linear>(P, cellAddress, off, p - glm::vec3(base), rgb);
}

// A label map's sample (RenderContract.h, "masks"): its label from the nearest voxel; a label with a
// table of its own blends it with the volume's (raw opacities times gradient opacities, corrected after
// the blend), then shades; any other sample is classified as without a mask. False: transparent.
template <bool Gradient, typename SampleGradient, typename Position>
inline bool labelledSample(const KernelParams& P, const RayLight& light, float s,
                           SampleGradient sampleGradient, std::size_t cellAddress,
                           const std::array<std::ptrdiff_t, 8>& off, const glm::vec3& f, Position position,
                           Classified& c) {
  const int label = P.labelData[cellAddress + off[nearestCorner(f)]];
  const transfer::TransferTable* own = label > 0 && label < P.labelCount ? P.labelTables[label] : nullptr;
  if (!own) {
    c = classify(P, s, Gradient && P.gradientOpacity);
    if (!(c.a > 0.0f)) return false;
    if constexpr (Gradient) return gradientStage(P, light, sampleGradient(), c, position);
    return true;
  }
  const Classified a = classify(P, s, true), b = classifyIn(*own, P.bins, s, true);
  float ga = 1.0f, gb = 1.0f, g2 = 0.0f;
  glm::vec3 gw(0.0f);
  if constexpr (Gradient) {
    gw = sampleGradient();
    g2 = gw.x * gw.x + gw.y * gw.y + gw.z * gw.z;
    const float gm = std::sqrt(g2);
    ga = gradientOpacityOf(*P.table, gm);
    gb = gradientOpacityOf(*own, gm);
  }
  const float w = P.labelBlend, u = 1.0f - w;
  c.a = correctOpacity(u * (a.a * ga) + w * (b.a * gb), P.stepOverUnit);
  if (!(c.a > 0.0f)) return false;
  for (int k = 0; k < 3; ++k) c.rgb[k] = u * a.rgb[k] + w * b.rgb[k];
  if constexpr (Gradient) shadeStage(P, light, gw, g2, c, position);
  return true;
}

// Composites a sample given as premultiplied colour and opacity (independent components).
TESSERA_ALWAYS_INLINE bool compositePremultiplied(const KernelParams& P, RayState& r, std::int64_t n,
                                                  const float c[4]) {
  const float t = 1.0f - r.rgba[3];
  r.rgba[0] += t * c[0];
  r.rgba[1] += t * c[1];
  r.rgba[2] += t * c[2];
  r.rgba[3] += t * c[3];
  if (r.depth == std::numeric_limits<float>::infinity()) r.depth = depthOf(P, r, n);
  return r.rgba[3] >= P.terminationThreshold;
}
// The other components' corner values and gradients at the ray's loaded cell, fetched once per cell
// as component 0's are (consecutive samples of a ray often share a cell).
struct ComponentCorners {
  float v[3][8];
  glm::vec3 g[3][8];
  unsigned valuesLoaded = 0, gradientsLoaded = 0;  // a bit per component 1, 2, 3
  void newCell() { valuesLoaded = gradientsLoaded = 0; }
};
// Independent components (RenderContract.h): each weighted component reconstructed from its own bricks
// at the loaded cell (component 0 is the sample's s, with its cached gradient), classified, gradient-
// opacity weighted and shaded with its own table and gradient (the stages above on its KernelParams),
// then combined (combineIndependent). False when nothing is to be composited.
template <typename T, bool Linear, bool Gradient, typename Estimator, typename FirstGradient,
          typename Position>
inline bool independentSample(const KernelParams& P, WorkerState& W, const RayLight& light, float s,
                              FirstGradient firstGradient, ComponentCorners& corners, std::size_t cellAddress,
                              const std::array<std::ptrdiff_t, 8>& off, const glm::ivec3& base,
                              const glm::ivec3& local, const glm::vec3& f, Position position, float out[4]) {
  float a[4], c[4][3];
  int count = 0;
  for (int i = 0; i <= P.independentCount; ++i) {
    const float weight = P.weights[i];
    if (!(weight > 0.0f)) continue;
    const KernelParams& C = i == 0 ? P : P.independent[i - 1];
    const T* data = static_cast<const T*>(C.data);
    const unsigned bit = 1u << i;  // bit 0 is never used: component 0 is the sample's own
    float si = s;
    int nearest = 0;
    if (i > 0) {
      float* v = corners.v[i - 1];
      if (!(corners.valuesLoaded & bit)) {
        for (int k = 0; k < 8; ++k) v[k] = float(data[cellAddress + off[k]]);
        corners.valuesLoaded |= bit;
      }
      si = reconstruct<Linear>(v, f, nearest);
    }
    Classified k = classify(C, si, Gradient && C.gradientOpacity);
    if (!(k.a > 0.0f)) continue;
    if constexpr (Gradient) {
      glm::vec3 gw;
      if (i == 0) {
        gw = firstGradient();
      } else {
        glm::vec3 gi;
        if constexpr (Linear) {
          glm::vec3* g = corners.g[i - 1];
          if (!(corners.gradientsLoaded & bit)) {
            cellGradients<Estimator>(C, W, data, cellAddress, off, base, local, g);
            corners.gradientsLoaded |= bit;
          }
          gi = trilinearBlend(g, f);
        } else {
          gi = cornerGradient<Estimator>(C, W, data, cellAddress, off, base, local, nearest);
        }
        gw = toWorld(C.gradientToWorld, gi);
      }
      ++W.counters.samplesShaded;
      if (!gradientStage(C, light, gw, k, position)) continue;
    }
    a[count] = weight * k.a;
    for (int ch = 0; ch < 3; ++ch) c[count][ch] = k.rgb[ch];
    ++count;
  }
  return combineIndependent(count, a, c, out);
}

}  // namespace kernel
}  // namespace tessera::render
