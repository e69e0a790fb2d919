// SPDX-License-Identifier: MIT
#include "core/render/Classification.h"

#include <algorithm>

#include "core/render/BrickClass.h"
#include "core/util/Timer.h"

namespace tessera::render {

Classification::Classification(const volume::BrickedVolume& bricked, const transfer::TransferFunction& tf) {
  util::Timer t;
  table_ = std::make_unique<transfer::TransferTable>(tf, bricked.bins());
  const volume::MinMaxOctree& oct = bricked.octree();
  brickClass_.resize(bricked.layout().brickCount());
  for (std::size_t b = 0; b < brickClass_.size(); ++b)
    brickClass_[b] = table_->transparent(oct.root(b).lo, oct.root(b).hi)   ? kBrickTransparent
                     : table_->allVisible(oct.root(b).lo, oct.root(b).hi) ? kBrickVisible
                                                                          : kBrickMixed;
  classifyLeaves(bricked);
  ms_ = t.ms();
}

// Leaf classes with the level of the largest transparent node holding each leaf; only mixed bricks
// need lookups (a transparent brick's leaves are transparent at level 0, a visible one's visible).
void Classification::classifyLeaves(const volume::BrickedVolume& bricked) {
  const volume::MinMaxOctree& oct = bricked.octree();
  const int leafLevel = oct.levels() - 1, side = 1 << leafLevel, leaves = side * side * side;
  leafSide_ = side;
  leafClass_.resize(brickClass_.size() * std::size_t(leaves) + 4);  // + 4: read as 32-bit words
  for (std::size_t b = 0; b < brickClass_.size(); ++b) {
    std::uint8_t* out = leafClass_.data() + b * std::size_t(leaves);
    if (brickClass_[b] != kBrickMixed) {
      std::fill_n(out, leaves, brickClass_[b] == kBrickVisible ? kLeafVisible : kLeafTransparent);
      continue;
    }
    auto transparent = [&](int level, const glm::ivec3& c) {
      const volume::BinRange& r = oct.node(b, oct.nodeIndex(level, c.x, c.y, c.z));
      return table_->transparent(r.lo, r.hi);
    };
    for (int z = 0; z < side; ++z)
      for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
          const glm::ivec3 c(x, y, z);
          const volume::BinRange& r = oct.node(b, oct.nodeIndex(leafLevel, x, y, z));
          std::uint8_t cls = table_->allVisible(r.lo, r.hi) ? kLeafVisible : kLeafMixed;
          if (table_->transparent(r.lo, r.hi)) {
            int level = leafLevel;
            while (level > 0 && transparent(level - 1, c >> (leafLevel - level + 1))) --level;
            cls = std::uint8_t(kLeafTransparent + level);
          }
          out[x + side * (y + side * z)] = cls;
        }
  }
}

}  // namespace tessera::render
