// SPDX-License-Identifier: MIT
// The packet kernels (PacketKernel.h), one source compiled for AVX2 and AVX-512 by Highway's
// foreach_target. Read beside marchBrick in RayKernel.h: each stage below is the scalar stage with the
// same operations in the same order, on 8 or 16 rays at once.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/render/PacketKernel.cpp"
#ifndef HWY_DISABLED_TARGETS
// Only the two paths Tessera dispatches to (plus Highway's baseline, which it never calls).
#define HWY_DISABLED_TARGETS (HWY_SSSE3 | HWY_SSE4 | HWY_AVX3_DL)
#endif
#include <hwy/foreach_target.h>  // re-includes this file once per target
#include <hwy/highway.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "core/render/GradientFill-inl.h"
#include "core/render/PacketComponents-inl.h"
#include "core/render/PacketKernel.h"
#include "core/render/PacketLanes-inl.h"
#include "core/render/PacketShading-inl.h"
#include "core/render/RayKernel.h"

HWY_BEFORE_NAMESPACE();
namespace tessera::render {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Tessera dispatches to AVX2 and AVX-512 only (Isa.h); Highway's baseline target compiles to nothing.
#if HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3

// The lanes' rays, structure of arrays. An empty lane (id < 0) is parked at the brick's first sample
// with a zero step, so its gathers stay inside the brick; its results are never used.
struct alignas(64) LaneState {
  std::int32_t id[kMaxLanes], n[kMaxLanes], end[kMaxLanes], lastCell[kMaxLanes];
  float ox[kMaxLanes], oy[kMaxLanes], oz[kMaxLanes], sx[kMaxLanes], sy[kMaxLanes], sz[kMaxLanes];
  float vx[kMaxLanes], vy[kMaxLanes], vz[kMaxLanes], hx[kMaxLanes], hy[kMaxLanes], hz[kMaxLanes];
  float r[kMaxLanes], g[kMaxLanes], b[kMaxLanes], a[kMaxLanes], depth[kMaxLanes], extreme[kMaxLanes];
  std::int32_t count[kMaxLanes];
  alignas(64) double sum[kMaxLanes];
};

template <typename T, bool Gradient, BlendMode Mode>
void marchPacket(const KernelParams& P, WorkerState& W, const BrickVisit& visit, int w) {
  const std::size_t b = visit.brick;
  using namespace kernel;
  const DF df;
  const DI di;
  const DU du;
  const int L = int(hn::Lanes(df));
  constexpr bool composite = Mode == BlendMode::Composite;
  // Composite and additive skip what is transparent: a zero-opacity sample adds nothing to either.
  constexpr bool skipsTransparent = composite || Mode == BlendMode::Additive;
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const volume::BrickLayout& layout = *P.layout;
  const int B = P.brickSize, shift = P.shift;
  const glm::ivec3 brickCoord = layout.brickCoord(b), brickOrigin = brickCoord << shift;
  const bool nodeSkipping = skipsTransparent && P.brickSkipping && P.brickClass[b] == kBrickMixed;
  const bool cellTests = skipsTransparent && P.cellCache && P.brickClass[b] != kBrickVisible;
  const bool cellOrNodeTests = nodeSkipping || cellTests;
  const bool colourComponents =
      P.componentMode == ComponentMode::MappedColour || P.componentMode == ComponentMode::DirectRgb;
  const std::uint8_t* leafClass = P.leafClass + b * std::size_t(P.leafSide * P.leafSide * P.leafSide);
  int leafSideShift = 0;
  while ((1 << leafSideShift) < P.leafSide) ++leafSideShift;
  const std::uint64_t* cellBits = cellTests ? P.cells->read(b) : nullptr;
  std::uint64_t* cellBitsW = nullptr;
  const std::uint8_t* brick =
      static_cast<const std::uint8_t*>(P.data) + b * P.brickVoxels * sizeof(T);
  // Byte steps to the +1 neighbour per axis, inside the brick and across its last layer (BrickLayout).
  const std::int32_t sz = std::int32_t(sizeof(T));
  const std::int64_t bx = std::int64_t(P.brickVoxels), by = bx * layout.bricks().x, bz = by * layout.bricks().y;
  const VI stepIn[3] = {hn::Set(di, sz), hn::Set(di, sz * B), hn::Set(di, sz * B * B)};
  const VI stepOut[3] = {hn::Set(di, std::int32_t((bx - P.mask) * sz)),
                         hn::Set(di, std::int32_t((by - std::int64_t(P.mask) * B) * sz)),
                         hn::Set(di, std::int32_t((bz - std::int64_t(P.mask) * B * B) * sz))};
  const std::uint32_t* visibleCounts = P.table->visibleCounts();
  if constexpr (Gradient) {
    W.grid.beginVisit();
    for (int c = 0; c < P.independentCount; ++c) W.componentGrids[c].beginVisit();
  }
  ++W.counters.brickVisits;

  LaneState S;
  // The visit's queue entries [visit.begin, visit.end) in worker order: the current worker's queue,
  // the entry in it, and how many entries of the brick come before that queue.
  std::size_t queueWorker = 0, queueIndex = 0, queueFirst = 0, taken = visit.begin;
  auto park = [&](int l) {
    S.id[l] = -1;
    S.n[l] = 0;
    S.end[l] = 1;
    S.ox[l] = float(brickOrigin.x);
    S.oy[l] = float(brickOrigin.y);
    S.oz[l] = float(brickOrigin.z);
    S.sx[l] = S.sy[l] = S.sz[l] = 0.0f;
    S.vx[l] = S.vy[l] = S.vz[l] = S.hx[l] = S.hy[l] = S.hz[l] = 0.0f;
    S.r[l] = S.g[l] = S.b[l] = S.a[l] = 0.0f;
    S.depth[l] = kInf;
    S.extreme[l] = 0.0f;
    S.count[l] = 0;
    S.sum[l] = 0.0;
    S.lastCell[l] = -1;
  };
  // Takes the next ray of the brick's queues into lane l (or parks it when they are empty).
  auto fill = [&](int l) {
    while (taken < visit.end && queueWorker < std::size_t(P.workers)) {
      const std::vector<std::uint32_t>& q = P.queues[queueWorker * P.brickCount + b];
      queueIndex = std::max(queueIndex, taken - queueFirst);
      if (queueIndex < q.size()) {
        ++taken;
        ++W.counters.rayPasses;
        const std::uint32_t id = q[queueIndex++];
        // The state of a ray a few places on is fetched while this one marches (it was written back
        // at another brick, often long ago).
        if (queueIndex + 8 < q.size()) {
          __builtin_prefetch(&P.rays[q[queueIndex + 8]]);
          if (Gradient && P.shading) __builtin_prefetch(&P.rayLights[q[queueIndex + 8]]);
        }
        const RayState& r = P.rays[id];
        S.id[l] = std::int32_t(id);
        S.n[l] = r.n;
        S.end[l] = r.nLast + 1;
        S.ox[l] = r.origin.x;
        S.oy[l] = r.origin.y;
        S.oz[l] = r.origin.z;
        S.sx[l] = r.step.x;
        S.sy[l] = r.step.y;
        S.sz[l] = r.step.z;
        if (Gradient && P.shading) {
          const RayLight& light = P.rayLights[id];
          S.vx[l] = light.view.x;
          S.vy[l] = light.view.y;
          S.vz[l] = light.view.z;
          S.hx[l] = light.half.x;
          S.hy[l] = light.half.y;
          S.hz[l] = light.half.z;
        }
        if constexpr (composite) {
          S.r[l] = r.rgba[0];
          S.g[l] = r.rgba[1];
          S.b[l] = r.rgba[2];
          S.a[l] = r.rgba[3];
        } else {
          S.extreme[l] = r.acc.extreme;
          S.count[l] = r.acc.count;
          S.sum[l] = r.acc.sum;
        }
        S.depth[l] = r.depth;
        S.lastCell[l] = -1;
        return;
      }
      queueFirst += q.size();
      ++queueWorker;
      queueIndex = 0;
    }
    park(l);
  };
  // Writes lane l's ray back; it ends (terminated or past its last sample) or moves to its next brick.
  auto retire = [&](int l, bool terminated) {
    RayState& r = P.rays[S.id[l]];
    r.n = S.n[l];
    if constexpr (composite) {
      r.rgba[0] = S.r[l];
      r.rgba[1] = S.g[l];
      r.rgba[2] = S.b[l];
      r.rgba[3] = S.a[l];
    } else {
      r.acc.extreme = S.extreme[l];
      r.acc.count = S.count[l];
      r.acc.sum = S.sum[l];
    }
    r.depth = S.depth[l];
    if (!terminated && r.n <= r.nLast) route(P, W, std::uint32_t(S.id[l]), brickOf(P, cellBase(P, samplePosition(P, r, r.n))), w);
    fill(l);
  };
  const VF zero = hn::Zero(df), one = hn::Set(df, 1.0f);
  const VF maxX = hn::Set(df, P.maxPosition.x), maxY = hn::Set(df, P.maxPosition.y), maxZ = hn::Set(df, P.maxPosition.z);
  const VI cellMaxX = hn::Set(di, P.cellMax.x), cellMaxY = hn::Set(di, P.cellMax.y), cellMaxZ = hn::Set(di, P.cellMax.z);
  const VI mask = hn::Set(di, P.mask), oneI = hn::Set(di, 1);
  const VI brickX = hn::Set(di, brickCoord.x), brickY = hn::Set(di, brickCoord.y), brickZ = hn::Set(di, brickCoord.z);
  // The lanes' cell-invisibility bits (CellCache's bit order read as 32-bit words): true where set.
  auto cellBitSet = [&](const std::uint64_t* bits, VI cell) {
    const VI word = hn::GatherIndex(di, reinterpret_cast<const std::int32_t*>(bits), hn::ShiftRight<5>(cell));
    return hn::Eq(hn::And(hn::BitCast(di, hn::BitCast(du, word) >> hn::BitCast(du, hn::And(cell, hn::Set(di, 31)))), oneI),
                  oneI);
  };
  // One lane's ray alone, L consecutive samples at a time: the first sample index in [m, end) whose
  // cell fails `keep` (end when none), with the kernel's position arithmetic per sample; `stays` says
  // whether that sample's cell is still in this brick (false at end). A lane that passes many cells this
  // way (known-invisible cells, a transparent octree node) costs one vector test per L samples instead
  // of a packet step, or a scalar test, per sample.
  const VI iota = hn::Iota(di, 0);
  auto advance = [&](int l, std::int64_t m, std::int64_t end, bool& stays, auto keep) {
    const VF ox = hn::Set(df, S.ox[l]), oy = hn::Set(df, S.oy[l]), oz = hn::Set(df, S.oz[l]);
    const VF sx = hn::Set(df, S.sx[l]), sy = hn::Set(df, S.sy[l]), sz = hn::Set(df, S.sz[l]);
    const VI endV = hn::Set(di, std::int32_t(end));
    for (;;) {
      const VI kk = hn::Add(hn::Set(di, std::int32_t(m)), iota);
      const VF k = hn::ConvertTo(df, kk);
      const VI cx = hn::Min(hn::ConvertTo(di, hn::Min(hn::Max(hn::Add(ox, hn::Mul(k, sx)), zero), maxX)), cellMaxX);
      const VI cy = hn::Min(hn::ConvertTo(di, hn::Min(hn::Max(hn::Add(oy, hn::Mul(k, sy)), zero), maxY)), cellMaxY);
      const VI cz = hn::Min(hn::ConvertTo(di, hn::Min(hn::Max(hn::Add(oz, hn::Mul(k, sz)), zero), maxZ)), cellMaxZ);
      const auto inBrick = hn::And(hn::Lt(kk, endV), hn::And(hn::And(hn::Eq(hn::ShiftRightSame(cx, shift), brickX),
                                                                     hn::Eq(hn::ShiftRightSame(cy, shift), brickY)),
                                                             hn::Eq(hn::ShiftRightSame(cz, shift), brickZ)));
      const auto ok = hn::And(inBrick, keep(cx, cy, cz));
      if (!hn::AllTrue(di, ok)) {
        const std::size_t f = hn::FindKnownFirstTrue(di, hn::Not(ok));
        stays = (laneBits(df, hn::RebindMask(df, inBrick)) >> f) & 1u;
        return m + std::int64_t(f);
      }
      m += L;
    }
  };
  // A lane in an invisible cell passes the following known-invisible cells of the brick. Returns true
  // when that takes it out of the brick or to the end of its run.
  auto skipInvisible = [&](int l) {
    std::int64_t m = S.n[l];
    bool stays = true;
    if (cellBits) {  // a shared visit may have no bits at all
      m = advance(l, m, S.end[l], stays, [&](VI cx, VI cy, VI cz) {
        return cellBitSet(cellBits, hn::Or(hn::And(cx, mask), hn::Or(hn::ShiftLeftSame(hn::And(cy, mask), shift),
                                                                      hn::ShiftLeftSame(hn::And(cz, mask), 2 * shift))));
      });
    }
    W.counters.skippedByCellCache += std::uint64_t(m - S.n[l]);
    S.n[l] = std::int32_t(m);
    S.lastCell[l] = -1;
    return !stays;
  };
  for (int l = 0; l < L; ++l) fill(l);

  const VF binMin = hn::Set(df, float(P.bins.minValue)), binScale = hn::Set(df, float(P.bins.scale));
  const VF binTop = hn::Set(df, float(P.bins.count - 1));
  const VI binTopI = hn::Set(di, P.bins.count - 1);

  // Cropping by regions (cropKeeps): the lanes whose sample lies in a region the crop keeps; the
  // others take no sample and no cell test (the scalar kernel's `continue`).
  const VU cropFlags = hn::Set(du, P.cropFlags);
  auto cropKept = [&](VF x, VF y, VF z) {
    auto part = [&](VF p, float lo, float hi) {  // 0 below min, 1 in [min, max], 2 above max
      return hn::IfThenElse(
          hn::RebindMask(di, hn::Lt(p, hn::Set(df, lo))), hn::Zero(di),
          hn::IfThenElse(hn::RebindMask(di, hn::Le(p, hn::Set(df, hi))), oneI, hn::Set(di, 2)));
    };
    const VI region = hn::Add(part(x, P.cropMin.x, P.cropMax.x),
                              hn::Add(hn::Mul(part(y, P.cropMin.y, P.cropMax.y), hn::Set(di, 3)),
                                      hn::Mul(part(z, P.cropMin.z, P.cropMax.z), hn::Set(di, 9))));
    const VU bit = hn::And(cropFlags >> hn::BitCast(du, region), hn::Set(du, 1u));
    return hn::RebindMask(df, hn::Ne(bit, hn::Zero(du)));
  };
  // One axis of the lanes' lattice positions at sample index k (kernel::samplePosition: origin + k step,
  // clamped to the volume); the cell is its truncation clamped to the last cell (kernel::cellBase).
  auto position = [&](VF k, const float* origin, const float* step, VF top) {
    return hn::Min(hn::Max(hn::Add(hn::Load(df, origin), hn::Mul(k, hn::Load(df, step))), zero), top);
  };

  for (;;) {
    const MF active = hn::RebindMask(df, hn::Not(hn::Lt(hn::Load(di, S.id), hn::Zero(di))));
    if (hn::AllFalse(df, active)) break;
    ++W.counters.packetSteps;
    W.counters.laneSteps += hn::CountTrue(df, active);
    std::uint32_t retireBits = 0, terminateBits = 0, skipBits = 0;
    const VI n = hn::Load(di, S.n);
    const VF k = hn::ConvertTo(df, n);
    const VF px = position(k, S.ox, S.sx, maxX), py = position(k, S.oy, S.sy, maxY), pz = position(k, S.oz, S.sz, maxZ);
    const VI baseX = hn::Min(hn::ConvertTo(di, px), cellMaxX);
    const VI baseY = hn::Min(hn::ConvertTo(di, py), cellMaxY);
    const VI baseZ = hn::Min(hn::ConvertTo(di, pz), cellMaxZ);
    const VI lxi = hn::And(baseX, mask), lyi = hn::And(baseY, mask), lzi = hn::And(baseZ, mask);
    const VI cell = hn::Or(lxi, hn::Or(hn::ShiftLeftSame(lyi, shift), hn::ShiftLeftSame(lzi, 2 * shift)));

    // Lanes that take sample n (sampled or known invisible) step on; jumped lanes moved already.
    MF stepping = active;
    MF sampling = P.cropRegions ? hn::And(active, cropKept(px, py, pz)) : active;
    MF testCell = hn::FirstN(df, 0);  // lanes entering a cell whose invisibility is not yet known
    if constexpr (skipsTransparent) {
      if (cellOrNodeTests) {
        const VI lastCell = hn::Load(di, S.lastCell);
        const MF changed = hn::And(active, hn::RebindMask(df, hn::Ne(cell, lastCell)));
        hn::Store(hn::IfThenElse(hn::RebindMask(di, changed), cell, lastCell), di, S.lastCell);
        if (!hn::AllFalse(df, changed)) {
          const int ls = P.leafShift;
          const VI leaf = hn::Or(hn::ShiftRightSame(lxi, ls),
                                 hn::Or(hn::ShiftLeftSame(hn::ShiftRightSame(lyi, ls), leafSideShift),
                                        hn::ShiftLeftSame(hn::ShiftRightSame(lzi, ls), 2 * leafSideShift)));
          const VI cls = hn::And(hn::GatherOffset(di, reinterpret_cast<const std::int32_t*>(leafClass), leaf),
                                 hn::Set(di, 0xFF));
          if (nodeSkipping) {
            const MF jump = hn::And(changed, hn::RebindMask(df, hn::Gt(cls, hn::Set(di, kLeafTransparent - 1))));
            const std::uint32_t jumpBits = laneBits(df, jump);
            if (jumpBits) {
              alignas(64) std::int32_t clsLane[kMaxLanes], xl[kMaxLanes], yl[kMaxLanes], zl[kMaxLanes];
              hn::Store(cls, di, clsLane);
              hn::Store(lxi, di, xl);
              hn::Store(lyi, di, yl);
              hn::Store(lzi, di, zl);
              forEachLane(jumpBits, [&](int l) {
                glm::ivec3 lo, hi;
                transparentNode(P, brickOrigin, glm::ivec3(xl[l], yl[l], zl[l]), std::uint8_t(clsLane[l]), lo, hi);
                // The first sample past the node (what exitRegion finds, walked L samples at a time).
                const VI loX = hn::Set(di, lo.x), loY = hn::Set(di, lo.y), loZ = hn::Set(di, lo.z);
                const VI hiX = hn::Set(di, hi.x), hiY = hn::Set(di, hi.y), hiZ = hn::Set(di, hi.z);
                bool stays = true;
                const std::int64_t m = advance(l, S.n[l] + 1, S.end[l], stays, [&](VI cx, VI cy, VI cz) {
                  return hn::Not(hn::Or(hn::Or(hn::Or(hn::Lt(cx, loX), hn::Gt(cx, hiX)), hn::Or(hn::Lt(cy, loY), hn::Gt(cy, hiY))),
                                        hn::Or(hn::Lt(cz, loZ), hn::Gt(cz, hiZ))));
                });
                W.counters.skippedByNode += std::uint64_t(m - S.n[l]);
                ++W.counters.nodeJumps;
                S.n[l] = std::int32_t(m);
                S.lastCell[l] = -1;
                if (!stays) retireBits |= 1u << l;
              });
              stepping = hn::AndNot(jump, stepping);
              sampling = hn::AndNot(jump, sampling);
            }
          }
          if (cellTests) {
            const MF unknown = hn::And(hn::And(changed, sampling),
                                       hn::RebindMask(df, hn::Ne(cls, hn::Set(di, kLeafVisible))));
            if (cellBits && !hn::AllFalse(df, unknown)) {
              const MF known = hn::And(unknown, hn::RebindMask(df, cellBitSet(cellBits, cell)));
              skipBits = laneBits(df, known);
              sampling = hn::AndNot(known, sampling);
              testCell = hn::AndNot(known, unknown);
            } else {
              testCell = unknown;
            }
          }
        }
      }
    }

    if (!hn::AllFalse(df, sampling)) {
      // Reconstruction: the cell's 8 corners through the per-axis neighbour steps (BrickLayout's table).
      const VI a0 = hn::Mul(cell, hn::Set(di, sz));
      const VI dx = stepOut[0];  // only for lanes on the last x layer (gatherRow)
      const VI dy = hn::IfThenElse(hn::Eq(lyi, mask), stepOut[1], stepIn[1]);
      const VI dz = hn::IfThenElse(hn::Eq(lzi, mask), stepOut[2], stepIn[2]);
      const VI a2 = hn::Add(a0, dy), a4 = hn::Add(a0, dz), a6 = hn::Add(a4, dy);
      const hn::Mask<DI> lastX = hn::Eq(lxi, mask);
      const bool anyLastX = !hn::AllFalse(di, lastX);
      const CellCorners corners{a0, a2, a4, a6, dx, lastX, anyLastX};
      VF v[8];
      gatherCorners<T>(brick, corners, v);
      if constexpr (skipsTransparent) {
        // A cell entered for the first time: the exact test (kernel::cellTransparent).
        if (!hn::AllFalse(df, testCell)) {
          const VF lo = hn::Min(hn::Min(hn::Min(v[0], v[1]), hn::Min(v[2], v[3])),
                                hn::Min(hn::Min(v[4], v[5]), hn::Min(v[6], v[7])));
          const VF hi = hn::Max(hn::Max(hn::Max(v[0], v[1]), hn::Max(v[2], v[3])),
                                hn::Max(hn::Max(v[4], v[5]), hn::Max(v[6], v[7])));
          // ValueBins::lowBin / highBin
          const VF plo = hn::Min(hn::Max(hn::Mul(hn::Sub(lo, binMin), binScale), zero), binTop);
          const VF phi = hn::Min(hn::Max(hn::Mul(hn::Sub(hi, binMin), binScale), zero), binTop);
          const VI binLo = hn::Max(hn::Sub(hn::ConvertTo(di, plo), hn::Set(di, P.bins.lowMargin)), hn::Zero(di));
          const VI binHi = hn::Min(hn::Add(hn::ConvertTo(di, phi), hn::Set(di, P.bins.highMargin)), binTopI);
          const std::int32_t* counts = reinterpret_cast<const std::int32_t*>(visibleCounts);
          const VI cLo = hn::GatherIndex(di, counts, binLo), cHi = hn::GatherIndex(di, counts, hn::Add(binHi, oneI));
          MF transparent = hn::And(testCell, hn::RebindMask(df, hn::Eq(cLo, cHi)));
          const MF constant = hn::AndNot(transparent, hn::And(testCell, hn::Eq(lo, hi)));
          if (!hn::AllFalse(df, constant)) {  // zero opacity at the entries a constant cell's value reads
            const VI i = hn::ConvertTo(di, plo), i1 = hn::Min(hn::Add(i, oneI), binTopI);
            const VI c0 = hn::GatherIndex(di, counts, i), c1 = hn::GatherIndex(di, counts, hn::Add(i, oneI));
            const VI c2 = hn::GatherIndex(di, counts, hn::Add(i1, oneI));
            const MF onEntry = hn::Eq(plo, hn::ConvertTo(df, i));
            const MF zero0 = hn::RebindMask(df, hn::Eq(c0, c1)), zero1 = hn::RebindMask(df, hn::Eq(c1, c2));
            // i1 is i or i + 1, so counts[i1 + 1] - counts[i1] is entry i1's visibility when i1 = i + 1
            // and entry i's (again) when i1 = i.
            transparent = hn::Or(transparent, hn::And(constant, hn::And(zero0, hn::Or(onEntry, zero1))));
          }
          const std::uint32_t bits = laneBits(df, transparent);
          if (bits && !visit.shared) {
            if (!cellBitsW) cellBits = cellBitsW = P.cells->write(b);
            alignas(64) std::int32_t cellLane[kMaxLanes];
            hn::Store(cell, di, cellLane);
            forEachLane(bits, [&](int l) { CellCache::set(cellBitsW, cellLane[l]); });
            W.counters.cellsMarkedInvisible += std::size_t(__builtin_popcount(bits));
          }
          if (bits) {
            skipBits |= bits;
            sampling = hn::AndNot(transparent, sampling);
          }
        }
      }
      const VF fx = hn::Sub(px, hn::ConvertTo(df, baseX));
      const VF fy = hn::Sub(py, hn::ConvertTo(df, baseY));
      const VF fz = hn::Sub(pz, hn::ConvertTo(df, baseZ));
      // A binary mask: no sample where the voxel nearest to it (kernel::nearestCorner) is outside.
      if (P.maskData && !hn::AllFalse(df, sampling)) {
        const VF half = hn::Set(df, 0.5f);
        // The nearest corner's byte offset in a brick of T (the gathers' neighbour steps), in voxels.
        const VI x = hn::IfThenElse(hn::RebindMask(di, hn::Ge(fx, half)),
                                    hn::IfThenElse(lastX, dx, stepIn[0]), hn::Zero(di));
        const VI y = hn::IfThenElseZero(hn::RebindMask(di, hn::Ge(fy, half)), dy);
        const VI z = hn::IfThenElseZero(hn::RebindMask(di, hn::Ge(fz, half)), dz);
        const VI bytes = hn::Add(hn::Add(hn::Add(a0, x), y), z);
        alignas(64) std::int32_t offset[kMaxLanes];
        hn::Store(sz == 1   ? bytes
                  : sz == 2 ? hn::ShiftRight<1>(bytes)
                            : hn::ShiftRight<2>(bytes),
                  di, offset);
        const std::uint8_t* maskBrick = P.maskData + b * P.brickVoxels;
        std::uint32_t outside = 0;
        forEachLane(laneBits(df, sampling), [&](int l) {
          if (!maskBrick[offset[l]]) outside |= 1u << l;
        });
        if (outside) {
          alignas(64) std::int32_t keep[kMaxLanes];
          for (int l = 0; l < L; ++l) keep[l] = (outside >> l) & 1u ? 0 : -1;
          sampling = hn::And(sampling, hn::RebindMask(df, hn::Ne(hn::Load(di, keep), hn::Zero(di))));
        }
      }
      const VF s = reconstructLanes(v, fx, fy, fz, !P.nearest);
      // The gradient's corner weights: trilinear, or one-hot at the nearest corner (the nearest
      // corner's gradient exactly: the other terms add zeros).
      const VF mid = hn::Set(df, 0.5f);
      const VF wx = P.nearest ? hn::IfThenElseZero(hn::Ge(fx, mid), one) : fx;
      const VF wy = P.nearest ? hn::IfThenElseZero(hn::Ge(fy, mid), one) : fy;
      const VF wz = P.nearest ? hn::IfThenElseZero(hn::Ge(fz, mid), one) : fz;
      W.counters.samples += hn::CountTrue(df, sampling);

      if constexpr (Mode == BlendMode::Maximum || Mode == BlendMode::Minimum) {
        const VF ext = hn::Load(df, S.extreme);
        const MF first = hn::RebindMask(df, hn::Eq(hn::Load(di, S.count), hn::Zero(di)));
        const MF better = Mode == BlendMode::Maximum ? hn::Gt(s, ext) : hn::Lt(s, ext);
        const MF update = hn::And(sampling, hn::Or(first, better));
        hn::Store(hn::IfThenElse(update, s, ext), df, S.extreme);
        forEachLane(laneBits(df, update), [&](int l) {
          RayState& r = P.rays[S.id[l]];
          S.depth[l] = float((r.lattice + double(S.n[l])) * P.sampleDistance);
          r.extremeSample = S.n[l];  // where the finish pass reads colour components
        });
        hn::Store(hn::IfThenElse(hn::RebindMask(di, sampling), oneI, hn::Load(di, S.count)), di, S.count);
      } else if constexpr (Mode == BlendMode::Additive) {
        // kernel::additive: opacity (raw) times the normalised scalar, summed in double per ray.
        const VF x = hn::Min(hn::Max(hn::Mul(hn::Sub(s, binMin), binScale), zero), binTop);
        const VI ti = hn::ConvertTo(di, x);
        const VI ti1 = hn::Min(hn::Add(ti, oneI), binTopI);
        const VF alpha = tableLerp(P.table->rawAlpha(), ti, ti1, hn::Sub(x, hn::ConvertTo(df, ti)), 1, 0);
        const float lo = P.rangeLow, hi = P.rangeHigh;
        const VF norm = hi > lo ? hn::Div(hn::Sub(s, hn::Set(df, lo)), hn::Set(df, hi - lo)) : zero;
        const VF w = hn::Mul(alpha, norm);
        const MF adds = hn::And(sampling, hn::Gt(w, zero));
        // Each half of the lanes promoted to double and added (+0.0 where a lane adds nothing: exact).
        const VF term = hn::IfThenElseZero(adds, hn::Mul(w, hn::Set(df, P.stepOverUnit)));
        const hn::Half<DF> dh;
        const hn::Repartition<double, DF> dd;
        const int half = L / 2;
        hn::Store(hn::Add(hn::Load(dd, S.sum), hn::PromoteTo(dd, hn::LowerHalf(dh, term))), dd, S.sum);
        hn::Store(hn::Add(hn::Load(dd, S.sum + half), hn::PromoteTo(dd, hn::UpperHalf(dh, term))), dd,
                  S.sum + half);
        forEachLane(laneBits(df, hn::And(adds, hn::Eq(hn::Load(df, S.depth), hn::Set(df, kInf)))),
                    [&](int l) {
                      S.depth[l] = float((P.rays[S.id[l]].lattice + double(S.n[l])) * P.sampleDistance);
                    });
      } else {
        // One function's classification (the table is premultiplied by nothing and step-corrected;
        // kernel order), gradient opacity and shading at the lanes' values s. C is the frame's view P or
        // an independent component's view, G its gradient grid. Gives a and the colour (zero where no
        // lane contributes); returns the lanes with a > 0.
        auto classifyAndShade = [&](const KernelParams& C, GradientGrid& G, VF s, VF& a, VF& cr, VF& cg,
                                    VF& cb) TESSERA_LAMBDA_ALWAYS_INLINE {
          const transfer::TransferTable& table = *C.table;
          const float* entries = reinterpret_cast<const float*>(table.entries());
          const VF binTopC = hn::Set(df, float(C.bins.count - 1));
          const VI binTopIC = hn::Set(di, C.bins.count - 1);
          const int gside = G.side(), gplane = gside * gside;
          // Classification (the table is premultiplied by nothing and step-corrected; kernel order).
          const VF x = hn::Min(hn::Max(hn::Mul(hn::Sub(s, hn::Set(df, float(C.bins.minValue))),
                                               hn::Set(df, float(C.bins.scale))),
                                       zero),
                               binTopC);
          const VI ti = hn::ConvertTo(di, x);
          const VI ti1 = hn::Min(hn::Add(ti, oneI), binTopIC);
          const VF tf = hn::Sub(x, hn::ConvertTo(df, ti));
          // Entries are {r, g, b, a}: one 64-bit gather per entry gives (b, a), one more (r, g).
          const VI e0 = hn::ShiftLeft<4>(ti), e1 = hn::ShiftLeft<4>(ti1);  // byte offsets of the entries
          VI b0, a0w, b1, a1w;
          gatherPair(entries, hn::Add(e0, hn::Set(di, 8)), b0, a0w);
          gatherPair(entries, hn::Add(e1, hn::Set(di, 8)), b1, a1w);
          a = Gradient && C.gradientOpacity ? tableLerp(table.rawAlpha(), ti, ti1, tf, 1, 0)
                                            : lerp(hn::BitCast(df, a0w), hn::BitCast(df, a1w), tf);
          MF contributing = hn::And(sampling, hn::Gt(a, zero));
          cr = cg = cb = zero;
          if (!hn::AllFalse(df, contributing)) {
            VI r0, g0w, r1, g1w;
            gatherPair(entries, e0, r0, g0w);
            gatherPair(entries, e1, r1, g1w);
            cr = lerp(hn::BitCast(df, r0), hn::BitCast(df, r1), tf);
            cg = lerp(hn::BitCast(df, g0w), hn::BitCast(df, g1w), tf);
            cb = lerp(hn::BitCast(df, b0), hn::BitCast(df, b1), tf);
            if (colourComponents) colourFromComponents<T>(P, b, corners, fx, fy, fz, cr, cg, cb);
            if constexpr (Gradient) {
              W.counters.samplesShaded += hn::CountTrue(df, contributing);
              // The sub-blocks of the lanes' cells not yet filled this visit are filled now.
              const int ss = G.subShift(), subAxisShift = shift - ss;
              const VI sub = hn::Or(hn::ShiftRightSame(lxi, ss),
                                    hn::Or(hn::ShiftLeftSame(hn::ShiftRightSame(lyi, ss), subAxisShift),
                                           hn::ShiftLeftSame(hn::ShiftRightSame(lzi, ss), 2 * subAxisShift)));
              const VI isFilled =
                  hn::And(hn::GatherOffset(di, reinterpret_cast<const std::int32_t*>(G.filled()), sub),
                          hn::Set(di, 0xFF));
              const std::uint32_t missing =
                  laneBits(df, hn::And(contributing, hn::RebindMask(df, hn::Eq(isFilled, hn::Zero(di)))));
              if (missing) {
                alignas(64) std::int32_t subLane[kMaxLanes];
                hn::Store(sub, di, subLane);
                forEachLane(missing, [&](int l) {
                  const int sb = subLane[l], m = (1 << subAxisShift) - 1;
                  if (G.filled()[sb]) return;  // another lane's, filled just now
                  fillSubBlock(G, layout, static_cast<const T*>(C.data), brickCoord,
                               glm::ivec3(sb & m, (sb >> subAxisShift) & m, sb >> (2 * subAxisShift)));
                  G.markFilled(sb);
                  const std::uint64_t points = (std::uint64_t(1) << ss) + 1;
                  W.counters.gradientsComputed += points * points * points;
                });
              }
              // The 8 corner gradients, blended with the trilinear weights (kernel::trilinearBlend).
              const VI g0 =
                  hn::Add(lxi, hn::Add(hn::Mul(lyi, hn::Set(di, gside)), hn::Mul(lzi, hn::Set(di, gplane))));
              const std::int32_t corner[8] = {0,      1,          gside,          gside + 1,
                                              gplane, gplane + 1, gplane + gside, gplane + gside + 1};
              const VF x0 = hn::Sub(one, wx), y0 = hn::Sub(one, wy), z0 = hn::Sub(one, wz);
              const VF wgt[8] = {hn::Mul(hn::Mul(x0, y0), z0), hn::Mul(hn::Mul(wx, y0), z0),
                                 hn::Mul(hn::Mul(x0, wy), z0), hn::Mul(hn::Mul(wx, wy), z0),
                                 hn::Mul(hn::Mul(x0, y0), wz), hn::Mul(hn::Mul(wx, y0), wz),
                                 hn::Mul(hn::Mul(x0, wy), wz), hn::Mul(hn::Mul(wx, wy), wz)};
              VF gi[3] = {zero, zero, zero};
              // Corners c and c + 1 are x neighbours, adjacent in each component: one 64-bit gather each.
              const VI g0b = hn::ShiftLeft<2>(g0);
              if (G.format() == GradientGrid::Format::Packed16) {
                // One 64-bit element per corner (GradientGrid.h): x and y as int16 halves, then z.
                const VF half = hn::Set(df, 0.5f);
                const VI g0q = hn::ShiftLeft<3>(g0);
                for (int c = 0; c < 8; ++c) {
                  VI xy, z;
                  gatherPair(G.words(), hn::Add(g0q, hn::Set(di, corner[c] * 8)), xy, z);
                  const VF g[3] = {
                      hn::Mul(half, hn::ConvertTo(df, hn::ShiftRight<16>(hn::ShiftLeft<16>(xy)))),
                      hn::Mul(half, hn::ConvertTo(df, hn::ShiftRight<16>(xy))),
                      hn::Mul(half, hn::ConvertTo(df, z))};
                  for (int axis = 0; axis < 3; ++axis) gi[axis] = hn::Add(gi[axis], hn::Mul(wgt[c], g[axis]));
                }
              } else if (G.format() == GradientGrid::Format::Packed10) {
                // One word per corner (GradientGrid.h): the three 10-bit differences, halved.
                const VF half = hn::Set(df, 0.5f);
                auto decode = [&](VI w, VF g[3]) {
                  g[0] = hn::Mul(half, hn::ConvertTo(df, hn::ShiftRight<22>(hn::ShiftLeft<22>(w))));
                  g[1] = hn::Mul(half, hn::ConvertTo(df, hn::ShiftRight<22>(hn::ShiftLeft<12>(w))));
                  g[2] = hn::Mul(half, hn::ConvertTo(df, hn::ShiftRight<22>(hn::ShiftLeft<2>(w))));
                };
                for (int c = 0; c < 8; c += 2) {
                  VI lo, hi;
                  gatherPair(G.words(), hn::Add(g0b, hn::Set(di, corner[c] * 4)), lo, hi);
                  VF gl[3], gh[3];
                  decode(lo, gl);
                  decode(hi, gh);
                  for (int axis = 0; axis < 3; ++axis)
                    gi[axis] = hn::Add(gi[axis], hn::Mul(wgt[c], gl[axis]));
                  for (int axis = 0; axis < 3; ++axis)
                    gi[axis] = hn::Add(gi[axis], hn::Mul(wgt[c + 1], gh[axis]));
                }
              } else {
                for (int c = 0; c < 8; c += 2) {
                  const VI bytes = hn::Add(g0b, hn::Set(di, corner[c] * 4));
                  VI lo[3], hi[3];
                  for (int axis = 0; axis < 3; ++axis)
                    gatherPair(G.component(axis), bytes, lo[axis], hi[axis]);
                  for (int axis = 0; axis < 3; ++axis)
                    gi[axis] = hn::Add(gi[axis], hn::Mul(wgt[c], hn::BitCast(df, lo[axis])));
                  for (int axis = 0; axis < 3; ++axis)
                    gi[axis] = hn::Add(gi[axis], hn::Mul(wgt[c + 1], hn::BitCast(df, hi[axis])));
                }
              }
              // To world space (kernel::toWorld).
              const glm::mat3& M = C.gradientToWorld;
              VF gw[3];
              for (int r = 0; r < 3; ++r)
                gw[r] = hn::Add(
                    hn::Add(hn::Mul(hn::Set(df, M[0][r]), gi[0]), hn::Mul(hn::Set(df, M[1][r]), gi[1])),
                    hn::Mul(hn::Set(df, M[2][r]), gi[2]));
              const VF g2 =
                  hn::Add(hn::Add(hn::Mul(gw[0], gw[0]), hn::Mul(gw[1], gw[1])), hn::Mul(gw[2], gw[2]));
              if (C.gradientOpacity) {
                const VF gm = hn::Sqrt(g2);
                const VF gx = hn::Min(hn::Mul(gm, hn::Set(df, table.gradientOpacityScale())),
                                      hn::Set(df, float(table.gradientOpacitySize() - 1)));
                a = hn::Mul(a, tableLookup(table.gradientOpacity(), table.gradientOpacitySize(), gx));
                // Step correction per lane through the contract's correctOpacity (std::pow: a vector pow
                // rounds differently).
                alignas(64) float al[kMaxLanes];
                hn::Store(a, df, al);
                forEachLane(laneBits(df, contributing),
                            [&](int l) { al[l] = correctOpacity(al[l], C.stepOverUnit); });
                a = hn::Load(df, al);
                contributing = hn::And(contributing, hn::Gt(a, zero));
              }
              if (P.shading) {
                const MF lit = hn::And(contributing, hn::Ge(g2, hn::Set(df, C.unshadedGradient2)));
                if (!hn::AllFalse(df, lit)) {
                  VF rgb[3] = {cr, cg, cb};
                  shadeLanes(P, {gw[0], gw[1], gw[2]}, g2, lit,
                             {hn::Load(df, S.vx), hn::Load(df, S.vy), hn::Load(df, S.vz)},
                             {hn::Load(df, S.hx), hn::Load(df, S.hy), hn::Load(df, S.hz)}, {px, py, pz}, rgb);
                  cr = rgb[0];
                  cg = rgb[1];
                  cb = rgb[2];
                }
              }
            }
          }
          return contributing;
        };
        VF a, cr, cg, cb;
        MF contributing;
        const bool premultiplied = P.independentCount > 0;
        if (!premultiplied) {
          contributing = classifyAndShade(P, W.grid, s, a, cr, cg, cb);
        } else {
          // Independent components (kernel::independentSample): each weighted component reconstructed
          // at the lanes' cells from its own bricks (the same addresses), classified and shaded with its
          // own function and gradients, then combined (combineIndependent) into a premultiplied colour.
          // A component that a lane leaves out adds exact zeros there.
          VF sum = zero, squares = zero, pr = zero, pg = zero, pb = zero;
          for (int i = 0; i <= P.independentCount; ++i) {
            const float weight = P.weights[i];
            if (!(weight > 0.0f)) continue;
            const KernelParams& C = i == 0 ? P : P.independent[i - 1];
            VF si = s;
            if (i > 0) {
              const std::uint8_t* data =
                  static_cast<const std::uint8_t*>(C.data) + b * P.brickVoxels * sizeof(T);
              VF w[8];
              gatherCorners<T>(data, corners, w);
              si = reconstructLanes(w, fx, fy, fz, !P.nearest);
            }
            VF ai, ri, gi, bi;
            const MF lanes =
                classifyAndShade(C, i == 0 ? W.grid : W.componentGrids[i - 1], si, ai, ri, gi, bi);
            const VF wa = hn::IfThenElse(lanes, hn::Mul(hn::Set(df, weight), ai), zero);
            sum = hn::Add(sum, wa);
            squares = hn::Add(squares, hn::Mul(wa, wa));
            pr = hn::Add(pr, hn::Mul(wa, ri));
            pg = hn::Add(pg, hn::Mul(wa, gi));
            pb = hn::Add(pb, hn::Mul(wa, bi));
          }
          contributing = hn::And(sampling, hn::Gt(sum, zero));
          cr = hn::Min(pr, one);
          cg = hn::Min(pg, one);
          cb = hn::Min(pb, one);
          a = hn::Min(hn::Div(squares, hn::IfThenElse(contributing, sum, one)), one);
        }
        if (!hn::AllFalse(df, contributing)) {
          // Front-to-back compositing and early termination.
          // A premultiplied colour (independent components) is weighted by 1 - A alone
          // (kernel::compositePremultiplied).
          const VF A = hn::Load(df, S.a);
          const VF t = hn::Sub(one, A);
          const VF wgt = premultiplied ? t : hn::Mul(t, a);
          // Whole-vector stores (not masked ones), so the next step's loads are forwarded from them.
          auto accumulate = [&](float* channel, VF c) {
            const VF old = hn::Load(df, channel);
            hn::Store(hn::IfThenElse(contributing, hn::Add(old, hn::Mul(wgt, c)), old), df, channel);
          };
          accumulate(S.r, cr);
          accumulate(S.g, cg);
          accumulate(S.b, cb);
          const VF A1 = hn::Add(A, premultiplied ? hn::Mul(t, a) : wgt);
          hn::Store(hn::IfThenElse(contributing, A1, A), df, S.a);
          const MF firstHit = hn::And(contributing, hn::Eq(hn::Load(df, S.depth), hn::Set(df, kInf)));
          forEachLane(laneBits(df, firstHit), [&](int l) {
            S.depth[l] = float((P.rays[S.id[l]].lattice + double(S.n[l])) * P.sampleDistance);
          });
          terminateBits = laneBits(df, hn::And(contributing, hn::Ge(A1, hn::Set(df, P.terminationThreshold))));
          W.counters.raysTerminatedEarly += std::uint64_t(__builtin_popcount(terminateBits));
        }
      }
    }
    // Step on; a lane past its run's end (or terminated) gives its ray back and takes the next one.
    // A terminated ray keeps the index of its last sample, as in the scalar kernel.
    // A lane whose next sample lies past the ray's end or outside the brick retires now (a vector
    // test of the next position: the same arithmetic as the next step's, so exactly the scalar
    // kernel's brick exit).
    const VI n1 = hn::Add(n, oneI);
    hn::Store(hn::IfThenElse(hn::RebindMask(di, stepping), n1, hn::Load(di, S.n)), di, S.n);  // jumped lanes moved
    forEachLane(terminateBits, [&](int l) { S.n[l] -= 1; });
    {
      const VF k1 = hn::ConvertTo(df, n1);
      const VF qx = position(k1, S.ox, S.sx, maxX), qy = position(k1, S.oy, S.sy, maxY), qz = position(k1, S.oz, S.sz, maxZ);
      const auto sameX = hn::Eq(hn::ShiftRightSame(hn::Min(hn::ConvertTo(di, qx), cellMaxX), shift), brickX);
      const auto sameY = hn::Eq(hn::ShiftRightSame(hn::Min(hn::ConvertTo(di, qy), cellMaxY), shift), brickY);
      const auto sameZ = hn::Eq(hn::ShiftRightSame(hn::Min(hn::ConvertTo(di, qz), cellMaxZ), shift), brickZ);
      const auto stays = hn::And(hn::And(sameX, sameY), hn::And(sameZ, hn::Lt(n1, hn::Load(di, S.end))));
      retireBits |= laneBits(df, hn::AndNot(hn::RebindMask(df, stays), stepping));
    }
    W.counters.skippedByCellCache += std::uint64_t(__builtin_popcount(skipBits));
    forEachLane(skipBits & ~retireBits, [&](int l) {
      if (skipInvisible(l)) retireBits |= 1u << l;
    });
    forEachLane(terminateBits, [&](int l) { retire(l, true); });
    forEachLane(retireBits & ~terminateBits, [&](int l) { retire(l, false); });
  }
}

template <typename T>
MarchFn selectForType(BlendMode mode, bool gradient) {
  switch (mode) {
    case BlendMode::Composite:
      return gradient ? &marchPacket<T, true, BlendMode::Composite> : &marchPacket<T, false, BlendMode::Composite>;
    case BlendMode::Maximum: return &marchPacket<T, false, BlendMode::Maximum>;
    case BlendMode::Minimum: return &marchPacket<T, false, BlendMode::Minimum>;
    case BlendMode::Additive:
      return &marchPacket<T, false, BlendMode::Additive>;
    // The scalar kernel runs these (packetKernel below).
    case BlendMode::Average:
    case BlendMode::OpacityWeightedAverage:
    case BlendMode::Isosurface: return nullptr;
  }
  return nullptr;
}

MarchFn selectPacket(volume::VoxelType type, BlendMode mode, bool gradient) {
  switch (type) {
    case volume::VoxelType::UInt8: return selectForType<std::uint8_t>(mode, gradient);
    case volume::VoxelType::Int16: return selectForType<std::int16_t>(mode, gradient);
    case volume::VoxelType::UInt16: return selectForType<std::uint16_t>(mode, gradient);
    case volume::VoxelType::Float32: return selectForType<float>(mode, gradient);
  }
  return nullptr;
}

#else
MarchFn selectPacket(volume::VoxelType, BlendMode, bool) { return nullptr; }
#endif

}  // namespace HWY_NAMESPACE
}  // namespace tessera::render
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace tessera::render {

MarchFn packetKernel(Isa isa, volume::VoxelType type, BlendMode mode, bool gradient,
                     const volume::BrickLayout& layout) {
  // Composite, MIP, MinIP and additive have packet kernels (linear and nearest interpolation); the
  // averages and isosurface (rarer, and cheap or skipped per sample) run the scalar kernel on every
  // ISA, so they are bit-identical
  // across ISAs by construction.
  if (mode != BlendMode::Composite && mode != BlendMode::Maximum && mode != BlendMode::Minimum &&
      mode != BlendMode::Additive)
    return nullptr;
  // Corner addresses are 32-bit byte offsets from the brick: the step to the next brick plane must fit.
  const std::int64_t plane = std::int64_t(layout.brickVoxels()) * layout.bricks().x * layout.bricks().y;
  if (plane * std::int64_t(volume::voxelSize(type)) >= (std::int64_t(1) << 31) - 64) return nullptr;
  switch (isa) {
#if HWY_TARGETS & HWY_AVX3
    case Isa::Avx512: return N_AVX3::selectPacket(type, mode, gradient);
#endif
#if HWY_TARGETS & HWY_AVX2
    case Isa::Avx2: return N_AVX2::selectPacket(type, mode, gradient);
#endif
    default: return nullptr;
  }
}

}  // namespace tessera::render
#endif
