// SPDX-License-Identifier: MIT
#pragma once
// tessera::render - the hot loop: marching the rays queued at one brick (seed 000's ProcessRay).
//
// Everything per sample of the scalar kernel lives in this file (OSPRay keeps its whole ray march in
// one place too), in named stages: the ray's run inside the brick (exitBrick, once per ray and brick),
// traversal skips (octree node, cell invisibility), reconstruction through the 8-neighbourhood lookup
// table (reconstruct), classification through the transfer table (classify), gradient through the
// 26-neighbourhood table and the gradient cache, gradient opacity and shading with the contract's
// correctOpacity / shadeColor (gradientStage), and one integrator per blend mode (composite with early
// termination, extreme, average). The packet kernels (PacketKernel.cpp) run the same stages on 8 or 16
// rays in the same order. It is a
// template over voxel type x interpolation x "needs a gradient" x blend mode, instantiated once per
// combination and chosen by one switch per frame (RaycasterFrame.cpp); there is no virtual call or
// std::function per sample. Kernels read flat views (KernelParams.h) filled once per frame.
//
// Exactness: a sample's position is origin + n * step with origin fixed per ray, so every
// skipping mechanism (entry points, transparent bricks, invisible cells) changes only where work
// starts, never which positions are sampled or how they are computed; a skipped sample is one whose
// opacity is provably zero, and compositing a zero-opacity sample changes nothing. Determinism: each
// ray's arithmetic is independent of which worker or in which order rays are processed.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/glm.hpp>

#include "core/render/BrickClass.h"
#include "core/render/GradientEstimator.h"
#include "core/render/KernelParams.h"
#include "core/render/RenderContract.h"
#include "core/util/Check.h"
#include "core/util/Inline.h"
#include "core/volume/BrickLayout.h"

namespace tessera::render {
namespace kernel {

inline float lerp(float a, float b, float f) { return a + f * (b - a); }

TESSERA_ALWAYS_INLINE glm::vec3 samplePosition(const KernelParams& P, const RayState& r, std::int64_t n) {
  const float k = float(n);
  // glm::clamp's order (max with 0, then min with the top), written out: GCC left glm's call out of line.
  return {std::min(std::max(r.origin.x + k * r.step.x, 0.0f), P.maxPosition.x),
          std::min(std::max(r.origin.y + k * r.step.y, 0.0f), P.maxPosition.y),
          std::min(std::max(r.origin.z + k * r.step.z, 0.0f), P.maxPosition.z)};
}

TESSERA_ALWAYS_INLINE glm::ivec3 cellBase(const KernelParams& P, const glm::vec3& p) {
  // p >= 0, so the conversion is floor; the minimum written out (GCC may leave glm's as a call).
  return {std::min(int(p.x), P.cellMax.x), std::min(int(p.y), P.cellMax.y), std::min(int(p.z), P.cellMax.z)};
}

TESSERA_ALWAYS_INLINE std::size_t brickOf(const KernelParams& P, const glm::ivec3& base) {
  return P.layout->brickIndex(base.x >> P.shift, base.y >> P.shift, base.z >> P.shift);
}

// Whether an iso value lies in [lo, hi].
inline bool isoValueIn(const KernelParams& P, float lo, float hi) {
  const float* end = P.isoValues + P.isoCount;
  const float* v = std::lower_bound(P.isoValues, end, lo);
  return v != end && *v <= hi;
}

// Whether a ray may pass brick b without sampling it, the image unchanged. Isosurface: no iso value
// lies between the ray's last scalar and the brick's values (all of [min(prev, brickMin), max(prev,
// brickMax)]), so no crossing can happen inside or at its faces; the brick's minimum then stands for the
// samples passed, which lie on the same side of every iso value.
inline bool brickSkippable(const KernelParams& P, const RayState& r, std::size_t b) {
  switch (P.blend) {
    case BlendMode::Composite:
    case BlendMode::Additive: return P.brickClass[b] == kBrickTransparent;
    case BlendMode::Maximum: return r.acc.count > 0 && P.brickMax[b] <= r.acc.extreme;
    case BlendMode::Minimum: return r.acc.count > 0 && P.brickMin[b] >= r.acc.extreme;
    case BlendMode::Average:
    case BlendMode::OpacityWeightedAverage: return false;
    case BlendMode::Isosurface: {
      const float lo = P.brickMin[b], hi = P.brickMax[b], prev = r.previous;
      return std::isnan(prev) ? !isoValueIn(P, lo, hi) : !isoValueIn(P, std::min(prev, lo), std::max(prev, hi));
    }
  }
  return false;
}

// First sample index after n whose cell base lies outside the cell box [lo, hi] (n's lies inside): a
// slab estimate corrected by exact tests with the same position arithmetic the kernel uses, so the
// result is exactly the first lattice sample outside whatever the estimate's rounding.
inline std::int64_t exitRegion(const KernelParams& P, const RayState& r, std::int64_t n, const glm::ivec3& lo,
                               const glm::ivec3& hi) {
  double tExit = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const float s = r.step[a];
    if (s > 0.0f && hi[a] < P.cellMax[a])  // a box reaching the last cell extends to the volume's end
      tExit = std::min(tExit, (double(hi[a] + 1) - double(r.origin[a])) / double(s));
    else if (s < 0.0f && lo[a] > 0)
      tExit = std::min(tExit, (double(lo[a]) - double(r.origin[a])) / double(s));
  }
  auto inside = [&](std::int64_t k) {
    const glm::ivec3 b = cellBase(P, samplePosition(P, r, k));
    return b.x >= lo.x && b.y >= lo.y && b.z >= lo.z && b.x <= hi.x && b.y <= hi.y && b.z <= hi.z;
  };
  // The samples inside form one run from n (the box is convex and float positions are monotone in k),
  // so starting at the estimate, walk back while the previous sample is outside and forward while this
  // one is inside: usually one test each way.
  std::int64_t m = r.nLast + 1;
  if (tExit < double(r.nLast)) m = std::max<std::int64_t>(n + 1, std::int64_t(std::ceil(tExit)));
  while (m - 1 > n && !inside(m - 1)) --m;
  while (m <= r.nLast && inside(m)) ++m;
  return m;
}

inline std::int64_t exitBrick(const KernelParams& P, const RayState& r, std::int64_t n, std::size_t b) {
  const glm::ivec3 lo = P.layout->brickCoord(b) << P.shift;
  return exitRegion(P, r, n, lo, lo + P.mask);
}

// The cell box of the largest transparent octree node holding cell `local` of brick b, from its
// leaf's class (kLeafTransparent + level).
inline void transparentNode(const KernelParams& P, const glm::ivec3& brickOrigin, const glm::ivec3& local,
                            std::uint8_t leafClass, glm::ivec3& lo, glm::ivec3& hi) {
  const int cells = P.octree->cellsPerNode(leafClass - kLeafTransparent);
  lo = brickOrigin + (local / cells) * cells;
  hi = lo + (cells - 1);
}

// Queues ray id at brick b for worker w, first passing through any bricks it may skip.
inline void route(const KernelParams& P, WorkerState& W, std::uint32_t id, std::size_t b, int w) {
  RayState& r = P.rays[id];
  while (P.brickSkipping && brickSkippable(P, r, b)) {
    const std::int64_t m = exitBrick(P, r, r.n, b);
    W.counters.skippedByBrick += std::uint64_t(m - r.n);
    ++W.counters.bricksSkipped;
    if (P.blend == BlendMode::Isosurface) r.previous = P.brickMin[b];
    r.n = std::int32_t(m);
    if (m > r.nLast) return;
    b = brickOf(P, cellBase(P, samplePosition(P, r, m)));
  }
  P.queues[std::size_t(w) * P.brickCount + b].push_back(id);
}

// The worker's gradient cache of the view's voxels (the volume's, or an independent component's).
inline GradientCache& gradientCacheOf(const KernelParams& P, WorkerState& W) {
  return P.gradientSlot == 0 ? W.gradients : W.componentGradients[P.gradientSlot - 1];
}

template <typename Estimator, typename T>
inline glm::vec3 cornerGradient(const KernelParams& P, WorkerState& W, const T* data, std::size_t cellAddress,
                                const std::array<std::ptrdiff_t, 8>& off, const glm::ivec3& base,
                                const glm::ivec3& local, int corner) {
  const glm::ivec3 d(corner & 1, (corner >> 1) & 1, corner >> 2);
  if (P.gradientCache) {
    GradientCache& cache = gradientCacheOf(P, W);
    const int ci = cache.index(local.x + d.x, local.y + d.y, local.z + d.z);
    if (cache.valid(ci)) {
      ++W.counters.gradientCacheHits;
      return cache.get(ci);
    }
    const glm::vec3 g = Estimator::atGridPoint(*P.layout, data, cellAddress + off[corner], base + d);
    ++W.counters.gradientsComputed;
    cache.put(ci, g);
    return g;
  }
  ++W.counters.gradientsComputed;
  return Estimator::atGridPoint(*P.layout, data, cellAddress + off[corner], base + d);
}

// The 8 corner gradients of a cell: cache entries of a cell's corners sit at fixed offsets from its
// first corner's entry, so the index is computed once per cell.
template <typename Estimator, typename T>
inline void cellGradients(const KernelParams& P, WorkerState& W, const T* data, std::size_t cellAddress,
                          const std::array<std::ptrdiff_t, 8>& off, const glm::ivec3& base, const glm::ivec3& local,
                          glm::vec3 g[8]) {
  if (!P.gradientCache) {
    for (int c = 0; c < 8; ++c) g[c] = cornerGradient<Estimator>(P, W, data, cellAddress, off, base, local, c);
    return;
  }
  GradientCache& cache = gradientCacheOf(P, W);
  const int side = P.brickSize + 1, plane = side * side;
  const int first = cache.index(local.x, local.y, local.z);
  const int entry[8] = {0, 1, side, side + 1, plane, plane + 1, plane + side, plane + side + 1};
  int hits = 0;
  for (int c = 0; c < 8; ++c) {
    const int ci = first + entry[c];
    if (cache.valid(ci)) {
      g[c] = cache.get(ci);
      ++hits;
    } else {
      g[c] = Estimator::atGridPoint(*P.layout, data, cellAddress + off[c],
                                    base + glm::ivec3(c & 1, (c >> 1) & 1, c >> 2));
      cache.put(ci, g[c]);
    }
  }
  W.counters.gradientCacheHits += std::uint64_t(hits);
  W.counters.gradientsComputed += std::uint64_t(8 - hits);
}

// Trilinear blend of the 8 corner vectors through the corner weights (cheaper than 7 vector lerps).
inline glm::vec3 trilinearBlend(const glm::vec3 g[8], const glm::vec3& f) {
  const float x0 = 1.0f - f.x, y0 = 1.0f - f.y, z0 = 1.0f - f.z;
  const float w[8] = {x0 * y0 * z0, f.x * y0 * z0, x0 * f.y * z0, f.x * f.y * z0,
                      x0 * y0 * f.z, f.x * y0 * f.z, x0 * f.y * f.z, f.x * f.y * f.z};
  glm::vec3 out(0.0f);
  for (int c = 0; c < 8; ++c) {
    out.x += w[c] * g[c].x;
    out.y += w[c] * g[c].y;
    out.z += w[c] * g[c].z;
  }
  return out;
}

inline glm::vec3 toWorld(const glm::mat3& m, const glm::vec3& g) {
  return {m[0][0] * g.x + m[1][0] * g.y + m[2][0] * g.z, m[0][1] * g.x + m[1][1] * g.y + m[2][1] * g.z,
          m[0][2] * g.x + m[1][2] * g.y + m[2][2] * g.z};
}

inline float tableLookup(const float* table, int size, float x) {
  const int i = int(x);
  const int i1 = std::min(i + 1, size - 1);
  return lerp(table[i], table[i1], x - float(i));
}

// ---- The stages of one sample, in kernel order (the packet kernels mirror each one) ----

// The cell corner nearest to fractional position f (halves round up).
inline int nearestCorner(const glm::vec3& f) {
  return int(f.x >= 0.5f) | (int(f.y >= 0.5f) << 1) | (int(f.z >= 0.5f) << 2);
}

// Reconstruction: trilinear (or nearest) from the cell's 8 corner values at fractional position f.
template <bool Linear>
inline float reconstruct(const float v[8], const glm::vec3& f, int& nearest) {
  if constexpr (Linear) {
    const float c00 = lerp(v[0], v[1], f.x), c10 = lerp(v[2], v[3], f.x);
    const float c01 = lerp(v[4], v[5], f.x), c11 = lerp(v[6], v[7], f.x);
    return lerp(lerp(c00, c10, f.y), lerp(c01, c11, f.y), f.z);
  } else {
    nearest = nearestCorner(f);
    return v[nearest];
  }
}

// Classification through the transfer table at scalar s: colour and opacity (step-corrected, or raw
// when gradient opacity still has to multiply it before the correction).
struct Classified {
  float rgb[3];
  float a;
};
inline Classified classifyIn(const transfer::TransferTable& T, const volume::ValueBins& bins, float s, bool rawOpacity) {
  const float x = bins.position(s);
  const int i = int(x), i1 = std::min(i + 1, bins.count - 1);
  const float f = x - float(i);
  const transfer::TableEntry &e0 = T.entries()[i], &e1 = T.entries()[i1];
  Classified c;
  c.a = rawOpacity ? lerp(T.rawAlpha()[i], T.rawAlpha()[i1], f) : lerp(e0.a, e1.a, f);
  c.rgb[0] = lerp(e0.r, e1.r, f);
  c.rgb[1] = lerp(e0.g, e1.g, f);
  c.rgb[2] = lerp(e0.b, e1.b, f);
  return c;
}
inline Classified classify(const KernelParams& P, float s, bool rawOpacity) { return classifyIn(*P.table, P.bins, s, rawOpacity); }

// Colour from components (RenderContract.h): the colour components' corners of the loaded cell
// (the same addresses in their bricks) reconstructed with the scalar's weights, then the colour
// function at component 0 (MappedComponent, the colour table read as classify reads its own) or the
// three channels (DirectRgb).
template <typename T, bool Linear>
inline void componentColour(const KernelParams& P, std::size_t cellAddress, const std::array<std::ptrdiff_t, 8>& off,
                            const glm::vec3& f, float rgb[3]) {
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
  const std::size_t cellAddress =
      brickOf(P, base) * P.brickVoxels + std::size_t(local.x + P.brickSize * (local.y + P.brickSize * local.z));
  const auto& off = P.layout->cellOffsets(volume::BrickLayout::cellCase(local.x, local.y, local.z, P.mask));
  componentColour<T, Linear>(P, cellAddress, off, p - glm::vec3(base), rgb);
}

// The exact invisibility test of a cell whose 8 corner values span [lo, hi]: zero opacity over the
// widened bin interval (ValueBins), or - for a constant cell (lo == hi), every sample of which is
// exactly lo, since trilinear interpolation of equal values returns the value - zero opacity at the
// entries classify() reads for lo with non-zero weight (entry i alone when lo falls on it, as integer
// voxels always do). The second test lets cells of a constant background that the transfer function
// maps to zero be skipped even where opacity rises in the very next bin (a ramp starting at the
// background value).
inline bool cellTransparent(const KernelParams& P, float lo, float hi) {
  const transfer::TransferTable& T = *P.table;
  if (T.transparent(P.bins.lowBin(lo), P.bins.highBin(hi))) return true;
  if (lo != hi) return false;
  const float x = P.bins.position(lo);
  const int i = int(x), i1 = std::min(i + 1, P.bins.count - 1);
  return T.transparent(i, i) && (x == float(i) || T.transparent(i1, i1));
}

// Classifies the extreme / mean scalar of a MIP / MinIP / average ray (no opacity correction): the
// premultiplied pixel.
inline void classifyOnce(const KernelParams& P, float s, float out[4]) {
  const Classified c = classify(P, s, true);
  for (int i = 0; i < 3; ++i) out[i] = c.rgb[i] * c.a;
  out[3] = c.a;
}

// Gradient opacity and shading of a classified sample from its world-space gradient gw (|gw|^2 = g2);
// returns false when the sample ends up transparent. The contract's functions (RenderContract.h):
// correctOpacity after the gradient-opacity factor; the light model with the specular table.
// `position` gives the sample's index-space position (positional lights only). With one directional
// light this is, operation for operation, the packet kernels' shading.
inline float dot3(const glm::vec3& a, const glm::vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <typename Position>
TESSERA_ALWAYS_INLINE void shadeStage(const KernelParams& P, const RayLight& ray, const glm::vec3& gw, float g2, Classified& c,
                       Position position) {
  if (!P.shading || !(g2 >= P.unshadedGradient2)) return;
  const float length = std::sqrt(g2);
  const float sign = litNormalSign(dot3(gw, ray.view), P.twoSided);
  auto pow = [&](float x) { return tableLookup(P.specularPow, 1025, x * 1024.0f); };
  float diffuse[3] = {P.ambient.x, P.ambient.y, P.ambient.z}, specular[3] = {0.0f, 0.0f, 0.0f};
  for (int i = 0; i < P.lightCount; ++i) {
    const KernelLight& light = P.lights[i];
    float fd, fs;
    if (!light.positional) {
      const glm::vec3 h = i == 0 ? ray.half : halfwayVector(light.direction, ray.view);
      lightFactors(sign * dot3(gw, light.direction) / length, sign * dot3(gw, h) / length, pow, fd, fs);
      for (int k = 0; k < 3; ++k) {
        diffuse[k] += light.diffuse[k] * fd;
        specular[k] += light.specular[k] * fs;
      }
      continue;
    }
    const glm::vec3 p = position();
    const glm::vec3 toLight = light.position - (P.indexToWorld * p + P.worldOrigin);
    const float d = std::sqrt(dot3(toLight, toLight));
    if (!(d > 0.0f)) continue;
    const glm::vec3 l = toLight / d;
    const float a = lightAttenuation(d, -dot3(l, light.direction), light.attenuation, light.spot, light.cosCone,
                                     light.exponent);
    lightFactors(sign * dot3(gw, l) / length, sign * dot3(gw, halfwayVector(l, ray.view)) / length, pow, fd, fs);
    for (int k = 0; k < 3; ++k) {
      diffuse[k] += light.diffuse[k] * a * fd;
      specular[k] += light.specular[k] * a * fs;
    }
  }
  shadeColor(c.rgb, diffuse, specular);
}
// The table's gradient opacity at world gradient magnitude gm (1 when it has none).
inline float gradientOpacityOf(const transfer::TransferTable& T, float gm) {
  if (!T.usesGradientOpacity()) return 1.0f;
  const float gx = std::min(gm * T.gradientOpacityScale(), float(T.gradientOpacitySize() - 1));
  return tableLookup(T.gradientOpacity(), T.gradientOpacitySize(), gx);
}
template <typename Position>
inline bool gradientStage(const KernelParams& P, const RayLight& ray, const glm::vec3& gw, Classified& c,
                          Position position) {
  const float g2 = gw.x * gw.x + gw.y * gw.y + gw.z * gw.z;
  if (P.gradientOpacity) {
    c.a *= gradientOpacityOf(*P.table, std::sqrt(g2));
    c.a = correctOpacity(c.a, P.stepOverUnit);
    if (!(c.a > 0.0f)) return false;
  }
  shadeStage(P, ray, gw, g2, c, position);
  return true;
}

// The integrators, one per blend mode. Composite returns true when the ray terminates.
inline float depthOf(const KernelParams& P, const RayState& r, std::int64_t n) {
  return float((r.lattice + double(n)) * P.sampleDistance);
}
inline bool composite(const KernelParams& P, RayState& r, std::int64_t n, const Classified& c) {
  const float wgt = (1.0f - r.rgba[3]) * c.a;
  r.rgba[0] += wgt * c.rgb[0];
  r.rgba[1] += wgt * c.rgb[1];
  r.rgba[2] += wgt * c.rgb[2];
  r.rgba[3] += wgt;
  if (r.depth == std::numeric_limits<float>::infinity()) r.depth = depthOf(P, r, n);
  return r.rgba[3] >= P.terminationThreshold;
}
// A label map's sample (RenderContract.h, "masks"): its label from the nearest voxel; a label with a
// table of its own blends it with the volume's (raw opacities times gradient opacities, corrected after
// the blend), then shades; any other sample is classified as without a mask. False: transparent.
template <bool Gradient, typename SampleGradient, typename Position>
inline bool labelledSample(const KernelParams& P, const RayLight& light, float s, SampleGradient sampleGradient,
                           std::size_t cellAddress, const std::array<std::ptrdiff_t, 8>& off, const glm::vec3& f,
                           Position position, Classified& c) {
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
TESSERA_ALWAYS_INLINE bool compositePremultiplied(const KernelParams& P, RayState& r, std::int64_t n, const float c[4]) {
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
