// SPDX-License-Identifier: MIT
// A bricked volume classified under a transfer function, on its own: a transparent brick or octree node
// holds no cell with a visible corner (checked against the transfer function itself, voxel by voxel),
// bricks with visible voxels are never transparent, leaves name the largest transparent node around
// them, and the all-visible and all-transparent functions classify everything one way.
#include "core/render/Classification.h"

#include <gtest/gtest.h>

#include "core/render/BrickClass.h"
#include "core/util/ThreadPool.h"
#include "core/volume/Fixtures.h"

namespace tessera::render {
namespace {

struct Bricked {
  volume::Volume volume;
  std::unique_ptr<volume::BrickedVolume> bricked;
};

Bricked sphere(int brickSize) {
  volume::FixtureSpec spec;
  spec.name = "sphere";
  spec.dims = {40, 36, 30};
  Bricked b{volume::makeFixture(spec), nullptr};
  util::ThreadPool pool(1);
  b.bricked = std::make_unique<volume::BrickedVolume>(b.volume, brickSize, pool);
  return b;
}

transfer::TransferFunction ramp(double zeroUpTo) {
  transfer::TransferFunction tf;
  tf.color = {{0.0, {1.0, 1.0, 1.0}}, {255.0, {1.0, 1.0, 1.0}}};
  tf.opacity = {{0.0, 0.0}, {zeroUpTo, 0.0}, {255.0, 0.9}};
  return tf;
}

// Whether every cell of the box [lo, hi) (cell coordinates) has all 8 corners at zero opacity.
bool cellsTransparent(const Bricked& b, const transfer::TransferFunction& tf, glm::ivec3 lo, glm::ivec3 hi) {
  const glm::ivec3 cellMax = b.volume.dims() - 1;
  hi = glm::min(hi, cellMax);
  for (int k = lo.z; k < hi.z; ++k)
    for (int j = lo.y; j < hi.y; ++j)
      for (int i = lo.x; i < hi.x; ++i)
        for (int c = 0; c < 8; ++c)
          if (tf.evalOpacity(b.bricked->value(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))) > 0.0) return false;
  return true;
}

TEST(Classification, TransparentBricksAndNodesHoldNoVisibleCell) {
  for (int brickSize : {8, 16}) {
    const Bricked b = sphere(brickSize);
    const transfer::TransferFunction tf = ramp(60.0);
    const Classification c(*b.bricked, tf);
    const volume::BrickLayout& L = b.bricked->layout();
    const volume::MinMaxOctree& oct = b.bricked->octree();
    ASSERT_EQ(c.brickClasses().size(), L.brickCount());
    const int side = c.leafSide(), leafLevel = oct.levels() - 1;
    int transparent = 0, visibleVoxels = 0;
    for (std::size_t brick = 0; brick < L.brickCount(); ++brick) {
      const glm::ivec3 origin = L.brickCoord(brick) * brickSize;
      const bool clear = cellsTransparent(b, tf, origin, origin + brickSize);
      if (c.brickClasses()[brick] == kBrickTransparent) {
        ++transparent;
        EXPECT_TRUE(clear) << "brick " << brick << " is called transparent but has a visible cell";
      }
      visibleVoxels += !clear;
      if (!clear) EXPECT_NE(c.brickClasses()[brick], kBrickTransparent);
      // Each leaf: a transparent one lies in a transparent node of the level it names.
      for (int z = 0; z < side; ++z)
        for (int y = 0; y < side; ++y)
          for (int x = 0; x < side; ++x) {
            const std::uint8_t cls = c.leafClasses()[brick * std::size_t(side * side * side) + std::size_t(x + side * (y + side * z))];
            if (cls < kLeafTransparent) continue;
            const int level = cls - kLeafTransparent, cells = oct.cellsPerNode(level);
            const glm::ivec3 node = (glm::ivec3(x, y, z) >> (leafLevel - level)) * cells;
            EXPECT_TRUE(cellsTransparent(b, tf, origin + node, origin + node + cells))
                << "brick " << brick << " leaf " << x << "," << y << "," << z << " level " << level;
          }
    }
    EXPECT_GT(transparent, 0) << "the sphere's corners are empty";
    EXPECT_GT(visibleVoxels, 0);
    EXPECT_EQ(c.leafClasses().size(), L.brickCount() * std::size_t(side * side * side) + 4);
  }
}

TEST(Classification, AllVisibleAndAllTransparentFunctions) {
  const Bricked b = sphere(16);
  transfer::TransferFunction everywhere;
  everywhere.opacity = {{0.0, 0.1}, {255.0, 0.9}};
  const Classification visible(*b.bricked, everywhere);
  for (std::uint8_t cls : visible.brickClasses()) EXPECT_EQ(cls, kBrickVisible);
  transfer::TransferFunction nowhere;
  nowhere.opacity = {{0.0, 0.0}, {255.0, 0.0}};
  const Classification none(*b.bricked, nowhere);
  for (std::uint8_t cls : none.brickClasses()) EXPECT_EQ(cls, kBrickTransparent);
  EXPECT_TRUE(none.table().fullyTransparent());
  EXPECT_GT(none.byteSize(), none.brickClasses().size());
}

}  // namespace
}  // namespace tessera::render
