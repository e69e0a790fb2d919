// SPDX-License-Identifier: MIT
// The packet kernels' shading stage (kernel::shadeStage on 8 or 16 lanes), per Highway target: every
// light of the frame - directional (the headlight among them) and positional with attenuation and spot
// cones, any colours - with the scalar stage's operations in its order, so both give the same bits.
// Included by PacketKernel.cpp inside its foreach_target loop (Highway's "-inl.h" convention).
#if defined(TESSERA_RENDER_PACKET_SHADING_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_RENDER_PACKET_SHADING_INL_H_
#undef TESSERA_RENDER_PACKET_SHADING_INL_H_
#else
#define TESSERA_RENDER_PACKET_SHADING_INL_H_
#endif

#include <hwy/highway.h>

#include "core/render/KernelParams.h"
#include "core/render/PacketLanes-inl.h"
#include "core/render/RenderContract.h"
#include "core/util/Inline.h"

HWY_BEFORE_NAMESPACE();
namespace tessera::render {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Tessera dispatches to AVX2 and AVX-512 only (Isa.h).
#if HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3

// A 3-vector per lane, structure of arrays.
struct Lanes3 {
  VF x, y, z;
};
inline VF dot3(const Lanes3& a, const Lanes3& b) {
  return hn::Add(hn::Add(hn::Mul(a.x, b.x), hn::Mul(a.y, b.y)), hn::Mul(a.z, b.z));
}
inline Lanes3 broadcast(const glm::vec3& v) {
  const DF df;
  return {hn::Set(df, v.x), hn::Set(df, v.y), hn::Set(df, v.z)};
}
// halfwayVector: normalize(l + v), zero where the sum is zero.
inline Lanes3 halfway(const Lanes3& l, const Lanes3& v) {
  const DF df;
  const Lanes3 h{hn::Add(l.x, v.x), hn::Add(l.y, v.y), hn::Add(l.z, v.z)};
  const VF length = hn::Sqrt(dot3(h, h));
  const MF some = hn::Gt(length, hn::Zero(df));
  const VF safe = hn::IfThenElse(some, length, hn::Set(df, 1.0f));
  return {hn::IfThenElseZero(some, hn::Div(h.x, safe)), hn::IfThenElseZero(some, hn::Div(h.y, safe)),
          hn::IfThenElseZero(some, hn::Div(h.z, safe))};
}

// Lights the lanes' colours in place where `lit`: gw the world gradients, g2 their squared lengths (at
// least the unlit threshold in lit lanes), view and half the rays' V and light 0's H (RayLight), p the
// samples' index-space positions (positional lights).
TESSERA_ALWAYS_INLINE void shadeLanes(const KernelParams& P, const Lanes3& gw, VF g2, MF lit,
                                      const Lanes3& view, const Lanes3& half, const Lanes3& p, VF rgb[3]) {
  const DF df;
  const VF zero = hn::Zero(df), one = hn::Set(df, 1.0f), minusOne = hn::Set(df, -1.0f);
  const VF length = hn::Sqrt(g2);
  const VF sign = P.twoSided ? hn::IfThenElse(hn::Gt(dot3(gw, view), zero), one, minusOne) : minusOne;
  // lightFactors with the engine's pow table: a light's diffuse and specular factors for L = l, H = h.
  auto factors = [&](const Lanes3& l, const Lanes3& h, VF& fd, VF& fs) {
    const VF nl = hn::Div(hn::Mul(sign, dot3(gw, l)), length);
    const VF nh = hn::Div(hn::Mul(sign, dot3(gw, h)), length);
    fd = hn::Min(hn::Max(nl, zero), one);
    fs = hn::IfThenElse(
        hn::Gt(nl, zero),
        tableLookup(P.specularPow, 1025, hn::Mul(hn::Min(hn::Max(nh, zero), one), hn::Set(df, 1024.0f))),
        zero);
  };
  if (P.oneGreyLight) {  // the common case (the headlight): one channel's terms serve all three
    const KernelLight& light = P.lights[0];
    VF fd, fs;
    factors(broadcast(light.direction), half, fd, fs);
    const VF diffuse = hn::Add(hn::Set(df, P.ambient.x), hn::Mul(hn::Set(df, light.diffuse.x), fd));
    const VF specular = hn::Add(zero, hn::Mul(hn::Set(df, light.specular.x), fs));
    for (int k = 0; k < 3; ++k)
      rgb[k] = hn::IfThenElse(lit, hn::Min(hn::Max(hn::Add(hn::Mul(rgb[k], diffuse), specular), zero), one),
                              rgb[k]);
    return;
  }
  VF diffuse[3] = {hn::Set(df, P.ambient.x), hn::Set(df, P.ambient.y), hn::Set(df, P.ambient.z)};
  VF specular[3] = {zero, zero, zero};
  // One light's terms added; a = its attenuation (none: directional).
  auto add = [&](const KernelLight& light, const Lanes3& l, const Lanes3& h, const VF* a) {
    VF fd, fs;
    factors(l, h, fd, fs);
    for (int k = 0; k < 3; ++k) {
      VF d = hn::Set(df, light.diffuse[k]), s = hn::Set(df, light.specular[k]);
      if (a) {
        d = hn::Mul(d, *a);
        s = hn::Mul(s, *a);
      }
      diffuse[k] = hn::Add(diffuse[k], hn::Mul(d, fd));
      specular[k] = hn::Add(specular[k], hn::Mul(s, fs));
    }
  };
  for (int i = 0; i < P.lightCount; ++i) {
    const KernelLight& light = P.lights[i];
    if (!light.positional) {
      const Lanes3 l = broadcast(light.direction);
      add(light, l, i == 0 ? half : halfway(l, view), nullptr);
      continue;
    }
    // From the sample to the light: its world position indexToWorld * p + worldOrigin (glm's order).
    const glm::mat3& M = P.indexToWorld;
    auto world = [&](int r, float origin) {
      return hn::Add(hn::Add(hn::Add(hn::Mul(hn::Set(df, M[0][r]), p.x), hn::Mul(hn::Set(df, M[1][r]), p.y)),
                             hn::Mul(hn::Set(df, M[2][r]), p.z)),
                     hn::Set(df, origin));
    };
    const Lanes3 toLight{hn::Sub(hn::Set(df, light.position.x), world(0, P.worldOrigin.x)),
                         hn::Sub(hn::Set(df, light.position.y), world(1, P.worldOrigin.y)),
                         hn::Sub(hn::Set(df, light.position.z), world(2, P.worldOrigin.z))};
    const VF d = hn::Sqrt(dot3(toLight, toLight));
    const MF reached = hn::And(lit, hn::Gt(d, zero));  // a light at the sample lights nothing
    if (hn::AllFalse(df, reached)) continue;
    const VF safe = hn::IfThenElse(reached, d, one);
    const Lanes3 l{hn::Div(toLight.x, safe), hn::Div(toLight.y, safe), hn::Div(toLight.z, safe)};
    const VF cosAxis = hn::Neg(dot3(l, broadcast(light.direction)));
    // lightAttenuation per lane (the contract's code: std::pow for the spot's exponent); zero where
    // the light does not reach, which adds exact zeros.
    alignas(64) float dl[kMaxLanes], cl[kMaxLanes], al[kMaxLanes] = {};
    hn::Store(d, df, dl);
    hn::Store(cosAxis, df, cl);
    forEachLane(laneBits(df, reached), [&](int lane) {
      al[lane] =
          lightAttenuation(dl[lane], cl[lane], light.attenuation, light.spot, light.cosCone, light.exponent);
    });
    const VF a = hn::Load(df, al);
    add(light, l, halfway(l, view), &a);
  }
  for (int k = 0; k < 3; ++k)
    rgb[k] = hn::IfThenElse(
        lit, hn::Min(hn::Max(hn::Add(hn::Mul(rgb[k], diffuse[k]), specular[k]), zero), one), rgb[k]);
}

#endif  // HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3

}  // namespace HWY_NAMESPACE
}  // namespace tessera::render
HWY_AFTER_NAMESPACE();

#endif  // include guard
