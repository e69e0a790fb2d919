// SPDX-License-Identifier: MIT
// The packet kernels' stage for colour components (ComponentStages.h's componentColour on 8 or 16
// lanes), per Highway target; included by PacketKernel.cpp inside its foreach_target loop (Highway's
// "-inl.h" convention: the guard toggles with HWY_TARGET_TOGGLE so each target gets its own copy).
#if defined(TESSERA_RENDER_PACKET_COMPONENTS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_RENDER_PACKET_COMPONENTS_INL_H_
#undef TESSERA_RENDER_PACKET_COMPONENTS_INL_H_
#else
#define TESSERA_RENDER_PACKET_COMPONENTS_INL_H_
#endif

#include <hwy/highway.h>

#include <cstddef>
#include <cstdint>

#include "core/render/KernelParams.h"
#include "core/render/PacketLanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace tessera::render {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3

// Colour from components (kernel::componentColour) at the lanes' cells of brick b: the colour
// components reconstructed from their bricks (the same addresses), then the colour table at component 0
// (MappedColour, read as the classification reads its table) or the three channels (DirectRgb).
template <typename T>
void colourFromComponents(const KernelParams& P, std::size_t b, const CellCorners& corners, VF fx, VF fy,
                          VF fz, VF& cr, VF& cg, VF& cb) {
  const DF df;
  const DI di;
  const VF zero = hn::Zero(df), one = hn::Set(df, 1.0f);
  const bool direct = P.componentMode == ComponentMode::DirectRgb;
  VF channel[3];
  for (int k = 0; k < (direct ? 3 : 1); ++k) {
    const std::uint8_t* data =
        static_cast<const std::uint8_t*>(P.colourData[k]) + b * P.brickVoxels * sizeof(T);
    VF w[8];
    gatherCorners<T>(data, corners, w);
    channel[k] = reconstructLanes(w, fx, fy, fz, !P.nearest);
  }
  if (direct) {  // rgbChannel
    VF* out[3] = {&cr, &cg, &cb};
    for (int k = 0; k < 3; ++k)
      *out[k] = hn::Min(
          hn::Max(hn::Mul(hn::Sub(channel[k], hn::Set(df, P.rgbOffset[k])), hn::Set(df, P.rgbScale[k])),
                  zero),
          one);
    return;
  }
  const volume::ValueBins& bins = P.colourBins;
  const VF x = hn::Min(
      hn::Max(hn::Mul(hn::Sub(channel[0], hn::Set(df, float(bins.minValue))), hn::Set(df, float(bins.scale))),
              zero),
      hn::Set(df, float(bins.count - 1)));
  const VI ti = hn::ConvertTo(di, x);
  const VI ti1 = hn::Min(hn::Add(ti, hn::Set(di, 1)), hn::Set(di, bins.count - 1));
  const VF tf = hn::Sub(x, hn::ConvertTo(df, ti));
  const float* entries = reinterpret_cast<const float*>(P.colourTable->entries());
  const VI e0 = hn::ShiftLeft<4>(ti), e1 = hn::ShiftLeft<4>(ti1);
  VI r0, g0, r1, g1, b0, a0, b1, a1;
  gatherPair(entries, e0, r0, g0);
  gatherPair(entries, e1, r1, g1);
  gatherPair(entries, hn::Add(e0, hn::Set(di, 8)), b0, a0);
  gatherPair(entries, hn::Add(e1, hn::Set(di, 8)), b1, a1);
  cr = lerp(hn::BitCast(df, r0), hn::BitCast(df, r1), tf);
  cg = lerp(hn::BitCast(df, g0), hn::BitCast(df, g1), tf);
  cb = lerp(hn::BitCast(df, b0), hn::BitCast(df, b1), tf);
}

#endif  // HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3

}  // namespace HWY_NAMESPACE
}  // namespace tessera::render
HWY_AFTER_NAMESPACE();

#endif  // include guard
