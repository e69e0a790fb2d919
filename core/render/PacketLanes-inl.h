// SPDX-License-Identifier: MIT
// The packet kernels' lane vocabulary, per Highway target: vector types, lane masks as bits, the
// 32/64-bit gathers of voxels and table entries, table lerps. Included by PacketKernel.cpp inside its
// foreach_target loop (Highway's "-inl.h" convention: the guard toggles with HWY_TARGET_TOGGLE so each
// target gets its own copy).
#if defined(TESSERA_RENDER_PACKET_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_RENDER_PACKET_LANES_INL_H_
#undef TESSERA_RENDER_PACKET_LANES_INL_H_
#else
#define TESSERA_RENDER_PACKET_LANES_INL_H_
#endif

#include <hwy/highway.h>

#include <cstdint>
#include <cstring>
#include <type_traits>

HWY_BEFORE_NAMESPACE();
namespace tessera::render {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Tessera dispatches to AVX2 and AVX-512 only (Isa.h).
#if HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using DU = hn::RebindToUnsigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;
using VU = hn::Vec<DU>;
using MF = hn::Mask<DF>;

constexpr int kMaxLanes = 16;

// Lane bits of a mask (lane i = bit i).
inline std::uint32_t laneBits(DF df, MF m) {
  std::uint8_t bytes[8] = {};
  hn::StoreMaskBits(df, m, bytes);
  std::uint32_t bits;
  std::memcpy(&bits, bytes, sizeof bits);
  return bits;
}

template <typename F>
inline void forEachLane(std::uint32_t bits, F&& f) {
  while (bits) {
    const int l = __builtin_ctz(bits);
    bits &= bits - 1;
    f(l);
  }
}

inline VF lerp(VF a, VF b, VF f) {
  return hn::Add(a, hn::Mul(f, hn::Sub(b, a)));
}

// Two adjacent 32-bit words per lane from one 64-bit gather (gathers cost per element, so this halves
// the cost of two 32-bit gathers): lo at byte offset `bytes` from base, hi at bytes + 4.
inline void gatherPair(const void* base, VI bytes, VI& lo, VI& hi) {
  const DI di;
  const hn::Repartition<std::int64_t, DI> d64;
  const hn::Half<DI> dh;
  const std::int64_t* b64 = static_cast<const std::int64_t*>(base);
  const VI w0 = hn::BitCast(di, hn::GatherOffset(d64, b64, hn::PromoteTo(d64, hn::LowerHalf(dh, bytes))));
  const VI w1 = hn::BitCast(di, hn::GatherOffset(d64, b64, hn::PromoteTo(d64, hn::UpperHalf(dh, bytes))));
  lo = hn::ConcatEven(di, w1, w0);
  hi = hn::ConcatOdd(di, w1, w0);
}

template <typename T>
inline VF voxelsFromWord(VI w) {
  const DF df;
  const DI di;
  if constexpr (std::is_same_v<T, std::uint8_t>)
    return hn::ConvertTo(df, hn::And(w, hn::Set(di, 0xFF)));
  else if constexpr (std::is_same_v<T, std::int16_t>)
    return hn::ConvertTo(df, hn::ShiftRight<16>(hn::ShiftLeft<16>(w)));
  else if constexpr (std::is_same_v<T, std::uint16_t>)
    return hn::ConvertTo(df, hn::And(w, hn::Set(di, 0xFFFF)));
  else
    return hn::BitCast(df, w);
}

// A voxel and its x+1 neighbour per lane. Inside the brick they are adjacent in memory, so one word
// (8- and 16-bit voxels: one 32-bit gather) or one 64-bit gather (float) holds both; lanes on the
// brick's last x layer take the neighbour from the next brick with one more gather, only when a lane
// needs it.
template <typename T>
inline void gatherRow(const std::uint8_t* brick, VI bytes, VI dx, hn::Mask<DI> lastX, bool anyLastX, VF& v0,
                      VF& v1) {
  const DI di;
  if constexpr (sizeof(T) == 4) {
    VI lo, hi;
    gatherPair(brick, bytes, lo, hi);
    if (anyLastX)
      hi = hn::IfThenElse(
          lastX, hn::GatherOffset(di, reinterpret_cast<const std::int32_t*>(brick), hn::Add(bytes, dx)), hi);
    v0 = voxelsFromWord<T>(lo);
    v1 = voxelsFromWord<T>(hi);
  } else {
    const VI w = hn::GatherOffset(di, reinterpret_cast<const std::int32_t*>(brick), bytes);
    VI next = hn::ShiftRight<8 * sizeof(T)>(w);  // the next voxel in the low bits (masked below)
    if (anyLastX)
      next = hn::IfThenElse(
          lastX, hn::GatherOffset(di, reinterpret_cast<const std::int32_t*>(brick), hn::Add(bytes, dx)),
          next);
    v0 = voxelsFromWord<T>(w);
    v1 = voxelsFromWord<T>(next);
  }
}

// A cell's 8 corners as the lanes address them: byte offsets from the brick of the first corner (a0),
// its y (a2), z (a4) and y-and-z (a6) neighbours; the x neighbour through gatherRow (dx for lanes on
// the brick's last x layer).
struct CellCorners {
  VI a0, a2, a4, a6, dx;
  hn::Mask<DI> lastX;
  bool anyLastX;
};
template <typename T>
inline void gatherCorners(const std::uint8_t* brick, const CellCorners& c, VF v[8]) {
  gatherRow<T>(brick, c.a0, c.dx, c.lastX, c.anyLastX, v[0], v[1]);
  gatherRow<T>(brick, c.a2, c.dx, c.lastX, c.anyLastX, v[2], v[3]);
  gatherRow<T>(brick, c.a4, c.dx, c.lastX, c.anyLastX, v[4], v[5]);
  gatherRow<T>(brick, c.a6, c.dx, c.lastX, c.anyLastX, v[6], v[7]);
}
// Nearest-neighbour reconstruction: the corner kernel::nearestCorner picks (halves round up), chosen
// lane by lane among the 8.
inline VF nearestOf(const VF v[8], VF fx, VF fy, VF fz) {
  const DF df;
  const VF half = hn::Set(df, 0.5f);
  const MF mx = hn::Ge(fx, half), my = hn::Ge(fy, half), mz = hn::Ge(fz, half);
  const VF y0 = hn::IfThenElse(my, hn::IfThenElse(mx, v[3], v[2]), hn::IfThenElse(mx, v[1], v[0]));
  const VF y1 = hn::IfThenElse(my, hn::IfThenElse(mx, v[7], v[6]), hn::IfThenElse(mx, v[5], v[4]));
  return hn::IfThenElse(mz, y1, y0);
}
// Trilinear reconstruction from the 8 corners at fractions (fx, fy, fz) (kernel::reconstruct's order).
inline VF trilinear(const VF v[8], VF fx, VF fy, VF fz) {
  const VF c00 = lerp(v[0], v[1], fx), c10 = lerp(v[2], v[3], fx), c01 = lerp(v[4], v[5], fx),
           c11 = lerp(v[6], v[7], fx);
  return lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz);
}
// kernel::reconstruct: trilinear, or the nearest corner.
inline VF reconstructLanes(const VF v[8], VF fx, VF fy, VF fz, bool linear) {
  return linear ? trilinear(v, fx, fy, fz) : nearestOf(v, fx, fy, fz);
}

// Table read with linear interpolation between entries (kernel::tableLookup); `stride` floats per entry.
inline VF tableLerp(const float* table, VI i, VI i1, VF f, int stride, int component) {
  const DF df;
  const DI di;
  const VI s = hn::Set(di, stride), c = hn::Set(di, component);
  const VF a = hn::GatherIndex(df, table, hn::Add(hn::Mul(i, s), c));
  const VF b = hn::GatherIndex(df, table, hn::Add(hn::Mul(i1, s), c));
  return lerp(a, b, f);
}

inline VF tableLookup(const float* table, int size, VF x) {
  const DF df;
  const DI di;
  const VI i = hn::ConvertTo(di, x);
  const VI i1 = hn::Min(hn::Add(i, hn::Set(di, 1)), hn::Set(di, size - 1));
  return tableLerp(table, i, i1, hn::Sub(x, hn::ConvertTo(df, i)), 1, 0);
}

#endif  // HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3

}  // namespace HWY_NAMESPACE
}  // namespace tessera::render
HWY_AFTER_NAMESPACE();

#endif  // include guard
