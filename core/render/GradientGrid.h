// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::GradientGrid - every grid-point gradient of one brick, filled in one pass.
//
// The packet kernels (PacketKernel.cpp) read a sample's 8 corner gradients with gathers, so they want
// the brick's gradients in place rather than the lazy GradientCache's test-and-compute per corner.
// fill() copies the brick plus a one-sample border (clamped at the volume's edges, which is the
// contract's replicated border) into a float scratch of (B+3)^3, then takes central differences for
// the (B+1)^3 grid points of the brick and the layer shared with the next one, in structure-of-arrays
// form (x, y, z components apart). The values are those of CentralDifferences::atGridPoint bit for bit:
// the same two samples, the same subtraction and the same halving (the kernels are compiled with
// -ffp-contract=off). For B = 32: 3 x 33^3 floats = 431 KB of gradients and 168 KB of scratch per
// worker. Filled lazily, at the first sample of a brick visit that needs a gradient.
#include <algorithm>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "core/volume/BrickLayout.h"

namespace tessera::render {

class GradientGrid {
 public:
  void resize(int brickSize) {
    side_ = brickSize + 1;
    const int e = brickSize + 3;
    const std::size_t n = std::size_t(side_) * side_ * side_;
    for (auto& c : g_) c.assign(n + kSlack, 0.0f);
    scratch_.assign(std::size_t(e) * e * e, 0.0f);
  }
  int side() const { return side_; }
  const float* component(int axis) const { return g_[axis].data(); }
  std::size_t byteSize() const { return (3 * g_[0].size() + scratch_.size()) * sizeof(float); }

  // Fills the gradients of brick `brick` (brick coordinates) of a volume with `dims` samples.
  template <typename T>
  void fill(const volume::BrickLayout& L, const T* data, const glm::ivec3& brick) {
    const int B = L.brickSize(), e = B + 3, side = side_;
    const glm::ivec3 dims = L.dims(), origin = brick * B;
    // Bricked address of each scratch coordinate -1 .. B+1 per axis, clamped to the volume.
    std::size_t axis[3][kMaxEdge];
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < e; ++i) axis[a][i] = L.axisAddress(a, std::clamp(origin[a] + i - 1, 0, dims[a] - 1));
    const bool rowInside = origin.x + B - 1 <= dims.x - 1;  // x = 0 .. B-1 contiguous in the brick
    float* S = scratch_.data();
    for (int z = 0; z < e; ++z)
      for (int y = 0; y < e; ++y) {
        float* row = S + (std::size_t(z) * e + y) * e;
        const T* src = data + axis[1][y] + axis[2][z];
        if (rowInside) {
          row[0] = float(src[axis[0][0]]);
          const T* inner = src + axis[0][1];
          for (int x = 0; x < B; ++x) row[x + 1] = float(inner[x]);
          row[B + 1] = float(src[axis[0][B + 1]]);
          row[B + 2] = float(src[axis[0][B + 2]]);
        } else {
          for (int x = 0; x < e; ++x) row[x] = float(src[axis[0][x]]);
        }
      }
    float *gx = g_[0].data(), *gy = g_[1].data(), *gz = g_[2].data();
    const std::ptrdiff_t sy = e, sz = std::ptrdiff_t(e) * e;
    for (int z = 0; z < side; ++z)
      for (int y = 0; y < side; ++y) {
        const float* c = S + (std::size_t(z + 1) * e + (y + 1)) * e + 1;
        const std::size_t o = (std::size_t(z) * side + y) * side;
        for (int x = 0; x < side; ++x) {
          gx[o + x] = 0.5f * (c[x + 1] - c[x - 1]);
          gy[o + x] = 0.5f * (c[x + sy] - c[x - sy]);
          gz[o + x] = 0.5f * (c[x + sz] - c[x - sz]);
        }
      }
  }

 private:
  static constexpr int kMaxEdge = 256 + 3;
  static constexpr std::size_t kSlack = 16;  // gathers never read past the end
  int side_ = 0;
  std::vector<float> g_[3];
  std::vector<float> scratch_;
};

}  // namespace tessera::render
