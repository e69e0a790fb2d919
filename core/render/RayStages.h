// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::kernel - the named stages of one sample of the scalar kernel, in kernel order
// (RayKernel.h marches them): lattice position and cell, the ray's runs inside a brick and an octree
// node (exitBrick, exitRegion), brick routing, corner gradients through the gradient cache,
// reconstruction, classification, the exact cell invisibility test, gradient opacity and shading
// (gradientStage) and compositing. Samples with several components or a mask have their own stages
// (ComponentStages.h). The packet kernels (PacketKernel.cpp) mirror each stage on 8 or 16 rays.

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

inline float lerp(float a, float b, float f) {
  return a + f * (b - a);
}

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
    case BlendMode::Additive:
      return P.brickClass[b] == kBrickTransparent;
    case BlendMode::Maximum:
      return r.acc.count > 0 && P.brickMax[b] <= r.acc.extreme;
    case BlendMode::Minimum:
      return r.acc.count > 0 && P.brickMin[b] >= r.acc.extreme;
    case BlendMode::Average:
    case BlendMode::OpacityWeightedAverage:
      return false;
    case BlendMode::Isosurface: {
      const float lo = P.brickMin[b], hi = P.brickMax[b], prev = r.previous;
      return std::isnan(prev) ? !isoValueIn(P, lo, hi)
                              : !isoValueIn(P, std::min(prev, lo), std::max(prev, hi));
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
                          const std::array<std::ptrdiff_t, 8>& off, const glm::ivec3& base,
                          const glm::ivec3& local, glm::vec3 g[8]) {
  if (!P.gradientCache) {
    for (int c = 0; c < 8; ++c)
      g[c] = cornerGradient<Estimator>(P, W, data, cellAddress, off, base, local, c);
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
  const float w[8] = {x0 * y0 * z0,  f.x * y0 * z0,  x0 * f.y * z0,  f.x * f.y * z0,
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
inline Classified classifyIn(const transfer::TransferTable& T, const volume::ValueBins& bins, float s,
                             bool rawOpacity) {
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
inline Classified classify(const KernelParams& P, float s, bool rawOpacity) {
  return classifyIn(*P.table, P.bins, s, rawOpacity);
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
inline float dot3(const glm::vec3& a, const glm::vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <typename Position>
TESSERA_ALWAYS_INLINE void shadeStage(const KernelParams& P, const RayLight& ray, const glm::vec3& gw,
                                      float g2, Classified& c, Position position) {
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
    const float a = lightAttenuation(d, -dot3(l, light.direction), light.attenuation, light.spot,
                                     light.cosCone, light.exponent);
    lightFactors(sign * dot3(gw, l) / length, sign * dot3(gw, halfwayVector(l, ray.view)) / length, pow, fd,
                 fs);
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
}  // namespace kernel
}  // namespace tessera::render
