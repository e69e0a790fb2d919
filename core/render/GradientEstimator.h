// SPDX-License-Identifier: MIT
#pragma once
// Gradient estimators for the kernels: the gradient at a grid point of the bricked volume.
//
// An estimator is a type with
//   template <typename T> static glm::vec3 atGridPoint(const volume::BrickLayout&, const T* data,
//                                                     std::size_t address, const glm::ivec3& g);
// returning the index-space gradient (data units per voxel) at grid point g, whose bricked address is
// `address`. The kernel (RayKernel.h) is a template over it, so a better estimator (e.g. a Sobel or
// higher-order one over the full 26-neighbourhood, which BrickLayout's table already addresses) is one
// more type and one more case where the kernel is chosen - no virtual call per sample. The gradient
// cache stores whatever the estimator returns; the sample gradient is the trilinear blend of its cell's
// 8 grid-point gradients (RenderContract.h).
#include <cstddef>

#include <glm/glm.hpp>

#include "core/volume/BrickLayout.h"

namespace tessera::render {

// The contract's estimator: central differences, clamped (replicated) at the volume borders.
struct CentralDifferences {
  // Grid points off the brick's faces read their 6 neighbours inside the brick (on the volume's high
  // border the +1 neighbour is the replicated padding, which is exactly the clamp); the others go
  // through the 26-neighbourhood table. Both read the same samples, so the result is the same.
  template <typename T>
  static glm::vec3 atGridPoint(const volume::BrickLayout& L, const T* data, std::size_t a, const glm::ivec3& g) {
    const unsigned inner = unsigned(L.mask() - 1);
    const glm::ivec3 l = g & L.mask();
    if (unsigned(l.x - 1) < inner && unsigned(l.y - 1) < inner && unsigned(l.z - 1) < inner) {
      const std::ptrdiff_t B = L.brickSize(), B2 = B * B;
      const T* c = data + a;
      return {0.5f * (float(c[1]) - float(c[-1])), 0.5f * (float(c[B]) - float(c[-B])),
              0.5f * (float(c[B2]) - float(c[-B2]))};
    }
    const int cs = L.neighbourCase(g.x, g.y, g.z), m = L.borderMask(g.x, g.y, g.z);
    auto at = [&](int dx, int dy, int dz) {
      return float(data[std::ptrdiff_t(a) + L.neighbourOffset(cs, m, volume::BrickLayout::neighbourIndex(dx, dy, dz))]);
    };
    return {0.5f * (at(1, 0, 0) - at(-1, 0, 0)), 0.5f * (at(0, 1, 0) - at(0, -1, 0)),
            0.5f * (at(0, 0, 1) - at(0, 0, -1))};
  }
};

}  // namespace tessera::render
