// SPDX-License-Identifier: MIT
// The bricked copy: octree intervals cover exactly what interpolation reads, non-finite voxels follow
// the contract, progress and cancellation work.
#include <gtest/gtest.h>

#include <thread>

#include <cmath>
#include <limits>

#include "core/util/Error.h"
#include "core/util/ThreadPool.h"
#include "core/volume/BrickedVolume.h"
#include "core/volume/Fixtures.h"

namespace tessera::volume {
namespace {

TEST(BrickedVolume, OctreeLeavesCoverTheirCellsCorners) {
  FixtureSpec s;
  s.name = "marschner-lobb";
  s.dims = {37, 29, 41};
  s.type = VoxelType::UInt16;
  const Volume v = makeFixture(s);
  util::ThreadPool pool(2);
  const BrickedVolume bv(v, 16, pool);
  const MinMaxOctree& oct = bv.octree();
  const int leaf = oct.leafCells(), level = oct.levels() - 1;
  const glm::ivec3 cellMax = glm::max(v.dims() - 2, glm::ivec3(0));
  for (std::size_t b = 0; b < bv.layout().brickCount(); ++b) {
    const glm::ivec3 b0 = bv.layout().brickCoord(b) * 16;
    for (int z = 0; z < (1 << level); ++z)
      for (int y = 0; y < (1 << level); ++y)
        for (int x = 0; x < (1 << level); ++x) {
          const BinRange r = oct.node(b, oct.nodeIndex(level, x, y, z));
          const glm::ivec3 c0 = b0 + glm::ivec3(x, y, z) * leaf;
          bool any = false;
          for (int k = c0.z; k < c0.z + leaf && k <= cellMax.z; ++k)
            for (int j = c0.y; j < c0.y + leaf && j <= cellMax.y; ++j)
              for (int i = c0.x; i < c0.x + leaf && i <= cellMax.x; ++i)
                for (int c = 0; c < 8; ++c) {
                  any = true;
                  const double val = v.value(std::min(i + (c & 1), v.dims().x - 1), std::min(j + ((c >> 1) & 1), v.dims().y - 1),
                                             std::min(k + (c >> 2), v.dims().z - 1));
                  const float pos = bv.bins().position(float(val));
                  // Table interpolation reads bins floor(pos) and, with non-zero weight only where pos
                  // is not an integer, floor(pos) + 1 (clamped); integer voxels sit on their bins.
                  const int i0 = int(pos), i1 = pos == float(i0) ? i0 : std::min(i0 + 1, bv.bins().count - 1);
                  ASSERT_LE(int(r.lo), i0) << "leaf misses a low corner value";
                  ASSERT_GE(int(r.hi), i1) << "leaf misses a high corner value";
                }
          if (!any) {
            EXPECT_GT(r.lo, r.hi) << "a leaf without sampled cells must be empty";
          }
        }
    // Inner nodes contain their children.
    for (int l = 0; l + 1 < oct.levels(); ++l) {
      const int n = 1 << l;
      for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
          for (int x = 0; x < n; ++x) {
            const BinRange p = oct.node(b, oct.nodeIndex(l, x, y, z));
            for (int c = 0; c < 8; ++c) {
              const BinRange ch = oct.node(b, oct.nodeIndex(l + 1, 2 * x + (c & 1), 2 * y + ((c >> 1) & 1), 2 * z + (c >> 2)));
              if (ch.lo > ch.hi) continue;
              EXPECT_LE(p.lo, ch.lo);
              EXPECT_GE(p.hi, ch.hi);
            }
          }
    }
  }
}

TEST(BrickedVolume, NonFiniteVoxelsFollowTheContract) {
  Geometry g;
  g.dims = {4, 4, 4};
  Volume v(VoxelType::Float32, g);
  float* p = v.data<float>();
  for (int i = 0; i < 64; ++i) p[i] = float(i);
  p[5] = std::numeric_limits<float>::quiet_NaN();
  p[6] = std::numeric_limits<float>::infinity();
  p[7] = -std::numeric_limits<float>::infinity();
  v.updateRange();
  EXPECT_TRUE(v.hasNonFinite());
  EXPECT_EQ(v.minValue(), 0.0);
  EXPECT_EQ(v.maxValue(), 63.0);
  util::ThreadPool pool(1);
  const BrickedVolume bv(v, 4, pool);
  EXPECT_EQ(bv.value(0, 2, 0), 8.0);  // an untouched voxel
  EXPECT_EQ(bv.value(1, 1, 0), 0.0);   // NaN -> minimum
  EXPECT_EQ(bv.value(2, 1, 0), 63.0);  // +Inf -> maximum
  EXPECT_EQ(bv.value(3, 1, 0), 0.0);   // -Inf -> minimum
  for (int i = 0; i < 64; ++i) EXPECT_TRUE(std::isfinite(bv.value(i % 4, (i / 4) % 4, i / 16)));
}

// Progress comes only from the thread that builds (a GUI's observers run on their own thread), never
// decreases and ends at 1; how many reports arrive depends on how many bricks that thread happens to
// take, so only "at least the final one" is asserted.
TEST(BrickedVolume, ReportsProgressOnTheCallingThreadAndCancels) {
  FixtureSpec s;
  s.dims = {64, 64, 64};
  const Volume v = makeFixture(s);
  util::ThreadPool pool(2);
  const std::thread::id caller = std::this_thread::get_id();
  double last = 0.0;
  int calls = 0, otherThread = 0;
  bool decreasing = false;
  const BrickedVolume bv(v, 8, pool, [&](double f) {
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    decreasing = decreasing || f < last;
    last = f;
    ++calls;
    if (std::this_thread::get_id() != caller) ++otherThread;
    return true;
  });
  EXPECT_GE(calls, 1);
  EXPECT_EQ(last, 1.0);
  EXPECT_FALSE(decreasing);
  EXPECT_EQ(otherThread, 0);
  EXPECT_THROW(BrickedVolume(v, 8, pool, [](double f) { return f < 0.2; }), util::Error);
}

}  // namespace
}  // namespace tessera::volume
