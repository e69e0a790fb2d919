// SPDX-License-Identifier: MIT
// The gradient sub-block fill of the packet kernels (GradientGrid.h), per Highway target: included by
// PacketKernel.cpp inside its foreach_target loop (Highway's "-inl.h" convention: the guard toggles with
// HWY_TARGET_TOGGLE so each target gets its own copy).
#if defined(TESSERA_RENDER_GRADIENT_FILL_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_RENDER_GRADIENT_FILL_INL_H_
#undef TESSERA_RENDER_GRADIENT_FILL_INL_H_
#else
#define TESSERA_RENDER_GRADIENT_FILL_INL_H_
#endif

#include <hwy/highway.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "core/render/GradientGrid.h"
#include "core/volume/BrickLayout.h"

HWY_BEFORE_NAMESPACE();
namespace tessera::render {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Tessera dispatches to AVX2 and AVX-512 only (Isa.h).
#if HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3

// Fills sub-block `sub` (sub-block coordinates) of the gradients of brick `brick` (brick coordinates):
// see GradientGrid.h. Integer voxels are differenced as int32 (the packed forms store the integer
// differences), others as float and halved; both are CentralDifferences::atGridPoint's values.
template <typename T>
void fillSubBlock(GradientGrid& grid, const volume::BrickLayout& L, const T* data, const glm::ivec3& brick,
                  const glm::ivec3& sub) {
  using DF = hn::ScalableTag<float>;
  using DI = hn::RebindToSigned<DF>;
  using VF = hn::Vec<DF>;
  using VI = hn::Vec<DI>;
  const int S = 1 << grid.subShift(), e = S + 3, e2 = e * e, side = grid.side();
  const glm::ivec3 dims = L.dims(), first = sub * S, origin = brick * L.brickSize() + first;
  const GradientGrid::Format format = grid.format();
  const bool packed = format != GradientGrid::Format::Float;
  // Bricked address of each scratch coordinate -1 .. S+1 per axis, clamped to the volume.
  std::size_t axis[3][8 + 3];
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < e; ++i) axis[a][i] = L.axisAddress(a, std::clamp(origin[a] + i - 1, 0, dims[a] - 1));
  // x = 0 .. S-1 of a row lie inside the volume, so contiguous in the brick: 8 at once when S = 8.
  const bool rowInside = origin.x + S - 1 <= dims.x - 1;
  const hn::FixedTag<std::int32_t, 8> d8;
  const hn::Rebind<T, decltype(d8)> dt;
  const hn::Rebind<float, decltype(d8)> d8f;
  auto copyValues = [&](auto* values) {
    using V = std::remove_pointer_t<decltype(values)>;
    // The rows are cache lines of the brick (and its neighbours') often not read yet this frame: all
    // of them are requested first, so their misses overlap instead of coming one row at a time.
    for (int z = 0; z < e; ++z)
      for (int y = 0; y < e; ++y) {
        const T* src = data + axis[1][y] + axis[2][z];
        __builtin_prefetch(src + axis[0][0]);
        __builtin_prefetch(src + axis[0][1]);
        __builtin_prefetch(src + axis[0][e - 1]);
      }
    for (int z = 0; z < e; ++z)
      for (int y = 0; y < e; ++y) {
        V* row = values + (std::size_t(z) * e + y) * e;
        const T* src = data + axis[1][y] + axis[2][z];
        if (!rowInside) {
          for (int x = 0; x < e; ++x) row[x] = V(src[axis[0][x]]);
          continue;
        }
        row[0] = V(src[axis[0][0]]);
        const T* inner = src + axis[0][1];
        if (S == 8) {
          if constexpr (std::is_same_v<T, float>) {
            hn::StoreU(hn::LoadU(dt, inner), d8f, reinterpret_cast<float*>(row + 1));  // V is float here
          } else if constexpr (std::is_same_v<V, std::int32_t>) {
            hn::StoreU(hn::PromoteTo(d8, hn::LoadU(dt, inner)), d8, row + 1);
          } else {
            hn::StoreU(hn::ConvertTo(d8f, hn::PromoteTo(d8, hn::LoadU(dt, inner))), d8f, row + 1);
          }
        } else {
          for (int x = 0; x < S; ++x) row[x + 1] = V(inner[x]);
        }
        row[S + 1] = V(src[axis[0][S + 1]]);
        row[S + 2] = V(src[axis[0][S + 2]]);
      }
  };
  // The differences at every scratch index from grid point (0,0,0) to (S,S,S), whole vectors (the
  // buffers have the slack), then the grid points' rows into the grid.
  const DI di;
  const DF df;
  const int N = int(hn::Lanes(di)), origin0 = e2 + e + 1, count = S * e2 + S * e + S + 1;
  auto gridOffset = [&](int y, int z) { return (std::size_t(first.z + z) * side + (first.y + y)) * side + first.x; };
  if (packed) {
    if constexpr (!std::is_same_v<T, float>) {
      std::int32_t* HWY_RESTRICT values = grid.intValues();
      copyValues(values);
      const std::int32_t* c = values + origin0;
      std::uint32_t* HWY_RESTRICT flat = grid.flatWords();
      const bool ten = format == GradientGrid::Format::Packed10;
      for (int i = 0; i < count; i += N) {
        const VI dx = hn::Sub(hn::LoadU(di, c + i + 1), hn::LoadU(di, c + i - 1));
        const VI dy = hn::Sub(hn::LoadU(di, c + i + e), hn::LoadU(di, c + i - e));
        const VI dz = hn::Sub(hn::LoadU(di, c + i + e2), hn::LoadU(di, c + i - e2));
        if (ten) {
          const VI m = hn::Set(di, 1023);
          const VI w = hn::Or(hn::And(dx, m), hn::Or(hn::ShiftLeft<10>(hn::And(dy, m)), hn::ShiftLeft<20>(hn::And(dz, m))));
          hn::StoreU(w, di, reinterpret_cast<std::int32_t*>(flat) + i);
        } else {
          const VI xy = hn::Or(hn::And(dx, hn::Set(di, 0xFFFF)), hn::ShiftLeft<16>(dy));
          hn::StoreInterleaved2(xy, dz, di, reinterpret_cast<std::int32_t*>(flat) + 2 * i);
        }
      }
      const int per = ten ? 1 : 2;
      std::uint32_t* HWY_RESTRICT words = grid.words();
      for (int z = 0; z <= S; ++z)
        for (int y = 0; y <= S; ++y)
          std::memcpy(words + per * gridOffset(y, z), flat + per * (z * e2 + y * e),
                      sizeof(std::uint32_t) * std::size_t(per * (S + 1)));
    }
    return;
  }
  float* HWY_RESTRICT values = grid.floatValues();
  copyValues(values);
  const float* c = values + origin0;
  float* HWY_RESTRICT flat[3] = {grid.flatFloats(0), grid.flatFloats(1), grid.flatFloats(2)};
  const VF half = hn::Set(df, 0.5f);
  for (int i = 0; i < count; i += N) {
    hn::StoreU(hn::Mul(half, hn::Sub(hn::LoadU(df, c + i + 1), hn::LoadU(df, c + i - 1))), df, flat[0] + i);
    hn::StoreU(hn::Mul(half, hn::Sub(hn::LoadU(df, c + i + e), hn::LoadU(df, c + i - e))), df, flat[1] + i);
    hn::StoreU(hn::Mul(half, hn::Sub(hn::LoadU(df, c + i + e2), hn::LoadU(df, c + i - e2))), df, flat[2] + i);
  }
  for (int a = 0; a < 3; ++a)
    for (int z = 0; z <= S; ++z)
      for (int y = 0; y <= S; ++y)
        std::memcpy(grid.component(a) + gridOffset(y, z), flat[a] + (z * e2 + y * e), sizeof(float) * std::size_t(S + 1));
}

#endif

}  // namespace HWY_NAMESPACE
}  // namespace tessera::render
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_RENDER_GRADIENT_FILL_INL_H_
