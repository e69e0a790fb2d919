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
// worker. Filled lazily, at the first sample of a brick visit that needs a gradient, by fillGrid in
// PacketKernel.cpp (compiled per instruction set there, so the loops vectorise to the path's width).
// Measured against taking the first K shaded samples of a visit from the lazy GradientCache lane by
// lane (CT head, one thread, AVX-512, tessera-render --stats): filling at once was fastest for every K
// tried - bone 512^2 at 1 mm 77 ms (K = 0), 80 (512), 89 (4096), 87 (never fill); soft tissue 768^2 at
// 0.5 mm 329, 345, 339, 394 ms - so the packet kernels always fill.
#include <cstddef>
#include <vector>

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

  float* component(int axis) { return g_[axis].data(); }
  float* scratch() { return scratch_.data(); }
  static constexpr int kMaxEdge = 256 + 3;  // scratch edge for the largest brick

 private:
  static constexpr std::size_t kSlack = 16;  // gathers never read past the end
  int side_ = 0;
  std::vector<float> g_[3];
  std::vector<float> scratch_;
};

}  // namespace tessera::render
