// SPDX-License-Identifier: MIT
// Volume::placedAs: the same voxels under another geometry, without a copy, with the range kept.
#include <gtest/gtest.h>

#include "core/util/Error.h"
#include "core/volume/Volume.h"

namespace tessera::volume {
namespace {

TEST(Volume, PlacedAsSharesTheVoxelsAndKeepsTheRange) {
  Geometry g;
  g.dims = {4, 3, 2};
  g.spacing = {0.5, 0.7, 2.0};
  g.origin = {-10.0, 4.0, 100.0};
  g.direction = glm::dmat3(glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1));
  auto source = std::make_shared<Volume>(VoxelType::Int16, g);
  source->setValue(1, 2, 1, -700);
  source->setValue(3, 0, 0, 1200);
  source->updateRange();

  Geometry plain;
  plain.dims = g.dims;
  plain.spacing = g.spacing;
  {
    const Volume placed = Volume::placedAs(source, plain);
    EXPECT_EQ(placed.bytes(), source->bytes()) << "no copy";
    EXPECT_TRUE(placed.wrapsExternalMemory());
    EXPECT_EQ(placed.type(), VoxelType::Int16);
    EXPECT_EQ(placed.geometry().origin, glm::dvec3(0.0));
    EXPECT_EQ(placed.geometry().direction, glm::dmat3(1.0));
    EXPECT_EQ(placed.minValue(), -700.0);
    EXPECT_EQ(placed.maxValue(), 1200.0);
    EXPECT_EQ(placed.value(1, 2, 1), -700.0);
  }

  // It keeps the source alive.
  std::weak_ptr<Volume> watch = source;
  {
    auto kept = std::make_shared<const Volume>(Volume::placedAs(source, plain));
    source.reset();
    EXPECT_FALSE(watch.expired());
    EXPECT_EQ(kept->value(3, 0, 0), 1200.0);
  }
  EXPECT_TRUE(watch.expired());

  plain.dims.z = 3;
  auto other = std::make_shared<const Volume>(VoxelType::UInt8, g);
  EXPECT_THROW(Volume::placedAs(other, plain), util::Error);
}

}  // namespace
}  // namespace tessera::volume
