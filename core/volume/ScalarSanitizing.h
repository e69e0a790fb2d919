// SPDX-License-Identifier: MIT
#pragma once
// Non-finite voxels (the rendering contract, core/render/RenderContract.h): NaN and -Inf read as the
// volume's finite minimum, +Inf as its finite maximum. Defined here, where bricking applies it once; the
// reference renderer calls the same function (through render::sanitizeScalar).
#include <cmath>
#include <limits>
#include <type_traits>

namespace tessera::volume {

template <typename T>
inline double sanitizeScalar(T v, double finiteMin, double finiteMax) {
  if constexpr (std::is_floating_point_v<T>) {
    if (std::isnan(v) || v == -std::numeric_limits<T>::infinity()) return finiteMin;
    if (v == std::numeric_limits<T>::infinity()) return finiteMax;
  } else {
    (void)finiteMin;
    (void)finiteMax;
  }
  return double(v);
}

}  // namespace tessera::volume
