// SPDX-License-Identifier: MIT
#pragma once
// tessera::volume::BrickLayout - addressing of a bricked volume (seed 000, section 3.2).
//
// Layout: bricks of B^3 samples (B = 2^shift per axis), bricks in linear order (x fastest), samples
// linear inside a brick (x fastest); dimensions padded to whole bricks. A sample's address is separable:
//   address(i, j, k) = ax(i) + ay(j) + az(k),  ax(i) = (i >> shift) * B^3 + (i & (B-1)), and so on,
// so the step to a neighbour depends only on whether the sample sits on the first / last layer of its
// brick along each axis - the same for every brick. Two global lookup tables hold those steps:
//   cellOffsets(c)  8 cases (per axis: last layer or not) x 8 corners of the trilinear cell whose
//                   first corner is the sample;
//   neighbourOffset(c, n)  27 cases (per axis: first layer / inside / last layer) x 27 neighbours
//                   (dx, dy, dz in {-1, 0, 1}); volume borders clamp (replicate) by remapping the
//                   neighbour index through borderRemap before the lookup, so a neighbour outside the
//                   volume reads the sample itself along that axis.
// No duplicated borders and no branches in the address computation. The padding (samples beyond dims
// inside the last bricks) holds replicated edge values, written by BrickedVolume.
#include <array>
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

namespace tessera::volume {

class BrickLayout {
 public:
  BrickLayout() = default;
  BrickLayout(const glm::ivec3& dims, int brickSize);

  int brickSize() const { return size_; }
  int shift() const { return shift_; }
  int mask() const { return size_ - 1; }
  std::size_t brickVoxels() const { return brickVoxels_; }
  const glm::ivec3& dims() const { return dims_; }
  const glm::ivec3& bricks() const { return bricks_; }  // bricks per axis
  std::size_t brickCount() const { return std::size_t(bricks_.x) * bricks_.y * bricks_.z; }
  std::size_t paddedVoxels() const { return brickCount() * brickVoxels_; }

  std::size_t brickIndex(int bx, int by, int bz) const {
    return std::size_t(bx) + std::size_t(bricks_.x) * (std::size_t(by) + std::size_t(bricks_.y) * bz);
  }
  glm::ivec3 brickCoord(std::size_t b) const {
    return {int(b % bricks_.x), int((b / bricks_.x) % bricks_.y), int(b / (std::size_t(bricks_.x) * bricks_.y))};
  }
  std::size_t axisAddress(int axis, int i) const {
    return std::size_t(i >> shift_) * axisBrickStride_[axis] + std::size_t(i & (size_ - 1)) * axisInnerStride_[axis];
  }
  std::size_t address(int i, int j, int k) const { return axisAddress(0, i) + axisAddress(1, j) + axisAddress(2, k); }

  // The 8-neighbourhood (trilinear cell) table. Case: bit a set when the first corner sits on the last
  // layer of its brick along axis a. Corner c: bit a set for +1 along axis a.
  static int cellCase(int li, int lj, int lk, int mask) {
    return int(li == mask) | (int(lj == mask) << 1) | (int(lk == mask) << 2);
  }
  const std::array<std::ptrdiff_t, 8>& cellOffsets(int cellCase) const { return cell_[cellCase]; }

  // The 26-neighbourhood table. Per axis class: 0 first layer, 1 inside, 2 last layer;
  // case = cx + 3 cy + 9 cz. Neighbour n = (dx+1) + 3 (dy+1) + 9 (dz+1).
  int neighbourCase(int i, int j, int k) const {
    return axisClass(i) + 3 * axisClass(j) + 9 * axisClass(k);
  }
  // Bits: 1 << (2a) at the low volume border of axis a (index 0), 1 << (2a+1) at the high border.
  int borderMask(int i, int j, int k) const {
    return int(i == 0) | (int(i == dims_.x - 1) << 1) | (int(j == 0) << 2) | (int(j == dims_.y - 1) << 3) |
           (int(k == 0) << 4) | (int(k == dims_.z - 1) << 5);
  }
  std::ptrdiff_t neighbourOffset(int neighbourCase, int borderMask, int n) const {
    return neighbour_[neighbourCase][borderRemap_[borderMask][n]];
  }
  static constexpr int neighbourIndex(int dx, int dy, int dz) { return (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1); }

 private:
  int axisClass(int i) const {
    const int l = i & (size_ - 1);
    return l == 0 ? 0 : (l == size_ - 1 ? 2 : 1);
  }
  glm::ivec3 dims_{0}, bricks_{0};
  int size_ = 0, shift_ = 0;
  std::size_t brickVoxels_ = 0;
  std::array<std::size_t, 3> axisBrickStride_{}, axisInnerStride_{};
  std::array<std::array<std::ptrdiff_t, 8>, 8> cell_{};
  std::array<std::array<std::ptrdiff_t, 27>, 27> neighbour_{};
  std::array<std::array<std::uint8_t, 27>, 64> borderRemap_{};
};

}  // namespace tessera::volume
