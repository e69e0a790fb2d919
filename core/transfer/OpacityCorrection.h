// SPDX-License-Identifier: MIT
#pragma once
// Opacity correction for the sample distance (the rendering contract, core/render/RenderContract.h):
// an opacity a given per unit distance becomes a' = 1 - (1 - a)^(dt / unitDistance) over a step dt.
// Defined here, where the transfer table is built from it; the kernels and the reference renderer call
// the same function (through render::correctOpacity).
#include <cmath>

namespace tessera::transfer {

template <typename Real>
inline Real correctOpacity(Real a, Real stepOverUnit) {
  if (a <= Real(0)) return Real(0);
  if (a >= Real(1)) return Real(1);
  return Real(1) - std::pow(Real(1) - a, stepOverUnit);
}

}  // namespace tessera::transfer
