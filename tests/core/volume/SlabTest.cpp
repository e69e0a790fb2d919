// SPDX-License-Identifier: MIT
// asSlab doubles each single-voxel axis into two equal layers centred on the slice, so the box of voxel
// centres (the sampling box) has the slice's thickness and every value stays as it was.
#include <gtest/gtest.h>

#include <cmath>

#include "core/render/RenderContract.h"
#include "core/volume/Slab.h"

namespace tessera::volume {
namespace {

TEST(Slab, ASingleSliceBecomesTwoEqualLayersCentredOnIt) {
  Geometry g;
  g.dims = {5, 4, 1};
  g.spacing = {0.5, 0.7, 2.5};
  g.origin = {10, -20, 30};
  const double a = 0.3;
  g.direction = glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, std::cos(a), std::sin(a)), glm::dvec3(0, -std::sin(a), std::cos(a)));
  Volume v(VoxelType::Int16, g);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 5; ++i) v.setValue(i, j, 0, i - 10 * j);
  v.updateRange();
  ASSERT_TRUE(hasSingleVoxelAxis(g));
  const Volume s = asSlab(v);
  EXPECT_EQ(s.dims(), glm::ivec3(5, 4, 2));
  EXPECT_EQ(s.geometry().spacing, g.spacing);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 5; ++i) EXPECT_EQ(s.value(i, j, k), v.value(i, j, 0)) << i << " " << j << " " << k;
  // The slab's two faces lie half the slice thickness either side of the slice, along its normal.
  const glm::dvec3 slice = g.indexToWorld({2, 1, 0});
  const glm::dvec3 below = s.geometry().indexToWorld({2, 1, 0}), above = s.geometry().indexToWorld({2, 1, 1});
  EXPECT_NEAR(glm::length(0.5 * (below + above) - slice), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(above - below), 2.5, 1e-12);
  EXPECT_EQ(s.minValue(), v.minValue());
  EXPECT_EQ(s.maxValue(), v.maxValue());
  // The sampling box had no thickness; now it has the slice's.
  glm::dvec3 lo, hi;
  ASSERT_TRUE(render::samplingBox(s.dims(), false, {}, {}, lo, hi));
  EXPECT_EQ(hi.z - lo.z, 1.0);
}

TEST(Slab, EverySingleVoxelAxisIsDoubled) {
  Geometry g;
  g.dims = {1, 3, 1};
  Volume v(VoxelType::Float32, g);
  for (int j = 0; j < 3; ++j) v.setValue(0, j, 0, 1.5 * j);
  const Volume s = asSlab(v);
  EXPECT_EQ(s.dims(), glm::ivec3(2, 3, 2));
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 2; ++i) EXPECT_EQ(s.value(i, j, k), 1.5 * j);
  EXPECT_EQ(s.geometry().origin, glm::dvec3(-0.5, 0.0, -0.5));
  Geometry full;
  full.dims = {2, 2, 2};
  EXPECT_FALSE(hasSingleVoxelAxis(full));
}

}  // namespace
}  // namespace tessera::volume
