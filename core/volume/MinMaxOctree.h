// SPDX-License-Identifier: MIT
#pragma once
// tessera::volume::MinMaxOctree - per-brick min-max octrees (seed 000, section 5.2).
//
// Every brick has the same complete octree: level 0 is the whole brick (B cells per axis), level L has
// 8^L nodes of B >> L cells, down to leaves of leafCells() cells: B / 4 clamped to [2, 8], so B = 32
// has three levels (32, 16, 8) as in seed 000 - 73 nodes, 0.45% of an int16 brick; leaves of 4 cells
// would skip a little more (about 5-10% fewer instructions per frame on the CT head) for 3.6%.
// Nodes of one brick are stored level by level, x fastest inside a level; the brick's nodes are contiguous. A node stores
// the ValueBins interval [lo, hi] of the samples its cells interpolate from (uint16 each: 4 bytes a
// node, as in the paper). Classification against a transfer function is one summed-table lookup per
// node, done on the fly (TransferTable::transparent), so a transfer-function change costs nothing here.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace tessera::volume {

struct BinRange {
  std::uint16_t lo, hi;
};

class MinMaxOctree {
 public:
  MinMaxOctree() = default;
  MinMaxOctree(int brickSize, std::size_t brickCount);

  int levels() const { return levels_; }
  int leafCells() const { return leafCells_; }
  int nodesPerBrick() const { return nodesPerBrick_; }
  int cellsPerNode(int level) const { return brickSize_ >> level; }
  int levelOffset(int level) const { return levelOffset_[level]; }
  int nodeIndex(int level, int x, int y, int z) const {
    const int n = 1 << level;
    return levelOffset_[level] + x + n * (y + n * z);
  }
  BinRange& node(std::size_t brick, int index) { return nodes_[brick * nodesPerBrick_ + index]; }
  const BinRange& node(std::size_t brick, int index) const { return nodes_[brick * nodesPerBrick_ + index]; }
  const BinRange& root(std::size_t brick) const { return node(brick, 0); }
  std::size_t byteSize() const { return nodes_.size() * sizeof(BinRange); }

  // Fills the inner levels of one brick from its leaves.
  void buildInnerLevels(std::size_t brick);

 private:
  int brickSize_ = 0, levels_ = 0, leafCells_ = 0, nodesPerBrick_ = 0;
  std::vector<int> levelOffset_;
  std::vector<BinRange> nodes_;
};

}  // namespace tessera::volume
