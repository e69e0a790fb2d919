// SPDX-License-Identifier: MIT
// crop keeps every kept voxel where it was in the world and refuses boxes outside the volume.
#include <gtest/gtest.h>

#include <cmath>

#include "core/util/Error.h"
#include "core/volume/Crop.h"

namespace tessera::volume {
namespace {

TEST(Crop, KeepsValuesAndWorldPositions) {
  Geometry g;
  g.dims = {6, 5, 4};
  g.spacing = {0.5, 0.7, 2.0};
  g.origin = {10, -20, 30};
  const double a = 0.4;
  g.direction = glm::dmat3(glm::dvec3(std::cos(a), std::sin(a), 0), glm::dvec3(-std::sin(a), std::cos(a), 0),
                           glm::dvec3(0, 0, 1));
  Volume v(VoxelType::Int16, g);
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 6; ++i) v.setValue(i, j, k, i + 10 * j + 100 * k);
  const glm::ivec3 lo(1, 2, 1), hi(5, 4, 4);
  const Volume c = crop(v, lo, hi);
  EXPECT_EQ(c.dims(), glm::ivec3(4, 2, 3));
  EXPECT_EQ(c.type(), VoxelType::Int16);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(c.value(i, j, k), v.value(i + 1, j + 2, k + 1));
        const glm::dvec3 d = c.geometry().indexToWorld({i, j, k}) - g.indexToWorld(glm::dvec3(i, j, k) + glm::dvec3(lo));
        EXPECT_NEAR(glm::length(d), 0.0, 1e-12);
      }
  EXPECT_EQ(c.minValue(), 121.0);
  EXPECT_EQ(c.maxValue(), 334.0);
}

TEST(Crop, RefusesEmptyOrOutsideBoxes) {
  Geometry g;
  g.dims = {4, 4, 4};
  const Volume v(VoxelType::UInt8, g);
  EXPECT_THROW(crop(v, {0, 0, 0}, {0, 4, 4}), util::Error);
  EXPECT_THROW(crop(v, {-1, 0, 0}, {2, 4, 4}), util::Error);
  EXPECT_THROW(crop(v, {0, 0, 0}, {4, 5, 4}), util::Error);
  EXPECT_EQ(crop(v, {0, 0, 0}, {4, 4, 4}).dims(), glm::ivec3(4));
}

}  // namespace
}  // namespace tessera::volume
