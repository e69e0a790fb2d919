// SPDX-License-Identifier: MIT
#include "core/volume/MinMaxOctree.h"

#include <algorithm>

namespace tessera::volume {

MinMaxOctree::MinMaxOctree(int brickSize, std::size_t brickCount) : brickSize_(brickSize) {
  leafCells_ = std::min(brickSize, std::clamp(brickSize / 4, 2, 8));  // depth 3 for B = 32, as in seed 000
  levels_ = 1;
  while ((brickSize >> (levels_ - 1)) > leafCells_) ++levels_;
  int offset = 0;
  for (int l = 0; l < levels_; ++l) {
    levelOffset_.push_back(offset);
    offset += 1 << (3 * l);
  }
  nodesPerBrick_ = offset;
  nodes_.assign(brickCount * std::size_t(nodesPerBrick_), BinRange{0, 0});
}

void MinMaxOctree::buildInnerLevels(std::size_t brick) {
  for (int l = levels_ - 2; l >= 0; --l) {
    const int n = 1 << l;
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          BinRange r{0xFFFF, 0};
          for (int c = 0; c < 8; ++c) {
            const BinRange& ch = node(brick, nodeIndex(l + 1, 2 * x + (c & 1), 2 * y + ((c >> 1) & 1), 2 * z + (c >> 2)));
            r.lo = std::min(r.lo, ch.lo);
            r.hi = std::max(r.hi, ch.hi);
          }
          node(brick, nodeIndex(l, x, y, z)) = r;
        }
  }
}

}  // namespace tessera::volume
