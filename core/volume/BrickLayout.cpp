// SPDX-License-Identifier: MIT
#include "core/volume/BrickLayout.h"

#include "core/util/Error.h"

namespace tessera::volume {

BrickLayout::BrickLayout(const glm::ivec3& dims, int brickSize) : dims_(dims), size_(brickSize) {
  if (brickSize < 2 || brickSize > 256 || (brickSize & (brickSize - 1)) != 0)
    throw util::Error("<bricking>", "brickSize", "must be a power of two in [2, 256]");
  while ((1 << shift_) < brickSize) ++shift_;
  bricks_ = (dims + brickSize - 1) / brickSize;
  brickVoxels_ = std::size_t(brickSize) * brickSize * brickSize;
  const std::size_t B = std::size_t(brickSize);
  axisBrickStride_ = {brickVoxels_, brickVoxels_ * bricks_.x, brickVoxels_ * bricks_.x * bricks_.y};
  axisInnerStride_ = {1, B, B * B};

  // Step along axis a by d in {-1, 0, +1} from a sample of class c (0 first, 1 inside, 2 last layer):
  // inside a brick it is the inner stride; across a brick face the brick stride minus the inner span.
  auto step = [&](int a, int c, int d) -> std::ptrdiff_t {
    const auto inner = std::ptrdiff_t(axisInnerStride_[a]);
    const auto across = std::ptrdiff_t(axisBrickStride_[a]) - std::ptrdiff_t(B - 1) * inner;
    if (d == 0) return 0;
    if (d > 0) return c == 2 ? across : inner;
    return c == 0 ? -across : -inner;
  };
  for (int cs = 0; cs < 8; ++cs)
    for (int corner = 0; corner < 8; ++corner) {
      std::ptrdiff_t off = 0;
      for (int a = 0; a < 3; ++a) off += step(a, (cs >> a) & 1 ? 2 : 1, (corner >> a) & 1);
      cell_[cs][corner] = off;
    }
  for (int cs = 0; cs < 27; ++cs)
    for (int n = 0; n < 27; ++n) {
      const int c[3] = {cs % 3, (cs / 3) % 3, cs / 9};
      const int d[3] = {n % 3 - 1, (n / 3) % 3 - 1, n / 9 - 1};
      std::ptrdiff_t off = 0;
      for (int a = 0; a < 3; ++a) off += step(a, c[a], d[a]);
      neighbour_[cs][n] = off;
    }
  for (int m = 0; m < 64; ++m)
    for (int n = 0; n < 27; ++n) {
      int d[3] = {n % 3 - 1, (n / 3) % 3 - 1, n / 9 - 1};
      for (int a = 0; a < 3; ++a) {
        if ((m >> (2 * a)) & 1 && d[a] < 0) d[a] = 0;
        if ((m >> (2 * a + 1)) & 1 && d[a] > 0) d[a] = 0;
      }
      borderRemap_[m][n] = std::uint8_t(neighbourIndex(d[0], d[1], d[2]));
    }
}

}  // namespace tessera::volume
