// SPDX-License-Identifier: MIT
// LUT addressing equals plain linear addressing, exhaustively: every sample of volumes whose sizes hit
// every brick position class (first / inside / last layer, volume borders, sizes below, at and above
// brick multiples), for several brick sizes, through both tables.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/util/Error.h"
#include "core/util/ThreadPool.h"
#include "core/volume/BrickedVolume.h"

namespace tessera::volume {
namespace {

Volume numbered(glm::ivec3 d) {
  Geometry g;
  g.dims = d;
  Volume v(VoxelType::Float32, g);
  float* p = v.data<float>();
  for (std::size_t i = 0; i < v.voxelCount(); ++i) p[i] = float(i);  // unique, exact in float
  v.updateRange();
  return v;
}

struct Case {
  glm::ivec3 dims;
  int brick;
};

// Each case: the numbered volume of the case's size, bricked with its brick size.
class BrickLayoutExhaustive : public ::testing::TestWithParam<Case> {
 protected:
  BrickLayoutExhaustive() : d(GetParam().dims), B(GetParam().brick), v(numbered(d)), bv(v, B, pool) {}
  const glm::ivec3 d;
  const int B;
  util::ThreadPool pool{2};
  const Volume v;
  const BrickedVolume bv;
};

TEST_P(BrickLayoutExhaustive, CellTableMatchesLinear) {
  const BrickLayout& L = bv.layout();
  const float* data = bv.data<float>();
  const glm::ivec3 cellMax = glm::max(d - 2, glm::ivec3(0));
  int cases[8] = {};
  for (int k = 0; k <= cellMax.z; ++k)
    for (int j = 0; j <= cellMax.y; ++j)
      for (int i = 0; i <= cellMax.x; ++i) {
        const int cs = BrickLayout::cellCase(i & L.mask(), j & L.mask(), k & L.mask(), L.mask());
        ++cases[cs];
        const auto& off = L.cellOffsets(cs);
        for (int c = 0; c < 8; ++c) {
          const int x = std::min(i + (c & 1), d.x - 1), y = std::min(j + ((c >> 1) & 1), d.y - 1),
                    z = std::min(k + (c >> 2), d.z - 1);
          ASSERT_EQ(data[std::ptrdiff_t(L.address(i, j, k)) + off[c]], v.value(x, y, z))
              << "cell " << i << "," << j << "," << k << " corner " << c << " case " << cs;
        }
      }
  // Sizes above a brick multiple exercise all 8 cases.
  if (d.x > B && d.y > B && d.z > B) {
    for (int cs = 0; cs < 8; ++cs) EXPECT_GT(cases[cs], 0) << "case " << cs << " never exercised";
  }
}

TEST_P(BrickLayoutExhaustive, NeighbourTableMatchesClampedLinear) {
  const BrickLayout& L = bv.layout();
  const float* data = bv.data<float>();
  for (int k = 0; k < d.z; ++k)
    for (int j = 0; j < d.y; ++j)
      for (int i = 0; i < d.x; ++i) {
        const int cs = L.neighbourCase(i, j, k), m = L.borderMask(i, j, k);
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int n = BrickLayout::neighbourIndex(dx, dy, dz);
              const int x = std::clamp(i + dx, 0, d.x - 1), y = std::clamp(j + dy, 0, d.y - 1),
                        z = std::clamp(k + dz, 0, d.z - 1);
              ASSERT_EQ(data[std::ptrdiff_t(L.address(i, j, k)) + L.neighbourOffset(cs, m, n)], v.value(x, y, z))
                  << "sample " << i << "," << j << "," << k << " neighbour " << dx << "," << dy << "," << dz;
            }
      }
}

TEST_P(BrickLayoutExhaustive, PaddingReplicatesEdges) {
  const glm::ivec3 padded = bv.layout().bricks() * B;
  for (int k = 0; k < padded.z; ++k)
    for (int j = 0; j < padded.y; ++j)
      for (int i = 0; i < padded.x; ++i)
        ASSERT_EQ(bv.value(i, j, k), v.value(std::min(i, d.x - 1), std::min(j, d.y - 1), std::min(k, d.z - 1)));
}

INSTANTIATE_TEST_SUITE_P(
    Sizes, BrickLayoutExhaustive,
    ::testing::Values(Case{{9, 9, 9}, 2}, Case{{1, 1, 1}, 4}, Case{{1, 7, 1}, 4}, Case{{17, 16, 15}, 4},
                      Case{{33, 31, 32}, 8}, Case{{5, 3, 2}, 8}, Case{{20, 19, 17}, 16}, Case{{33, 34, 35}, 16},
                      Case{{65, 63, 64}, 32}, Case{{40, 70, 3}, 64}),
    [](const auto& info) {
      const auto& c = info.param;
      return std::to_string(c.dims.x) + "x" + std::to_string(c.dims.y) + "x" + std::to_string(c.dims.z) + "_B" +
             std::to_string(c.brick);
    });

TEST(BrickLayout, RejectsBadBrickSizes) {
  EXPECT_THROW(BrickLayout({8, 8, 8}, 3), util::Error);
  EXPECT_THROW(BrickLayout({8, 8, 8}, 1), util::Error);
  EXPECT_THROW(BrickLayout({8, 8, 8}, 512), util::Error);
}

}  // namespace
}  // namespace tessera::volume
