// SPDX-License-Identifier: MIT
// The central-difference estimator on the bricked layout equals the clamped central difference on
// the linear volume at every grid point - both its fast interior path and its table path - for sizes
// that put grid points on every brick face and volume border (including axes of 1 and 2 voxels).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/render/GradientEstimator.h"
#include "core/util/ThreadPool.h"
#include "core/volume/BrickedVolume.h"

namespace tessera::render {
namespace {

TEST(CentralDifferences, EqualsClampedDifferencesEverywhere) {
  util::ThreadPool pool(1);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> value(-1000, 3000);
  for (const glm::ivec3 d : {glm::ivec3(31, 33, 2), glm::ivec3(2, 2, 2), glm::ivec3(1, 5, 9), glm::ivec3(17, 16, 15),
                             glm::ivec3(33, 3, 34)})
    for (int B : {2, 4, 8, 16}) {
      volume::Geometry g;
      g.dims = d;
      volume::Volume v(volume::VoxelType::Int16, g);
      for (std::size_t i = 0; i < v.voxelCount(); ++i) v.data<std::int16_t>()[i] = std::int16_t(value(rng));
      v.updateRange();
      const volume::BrickedVolume bv(v, B, pool);
      const auto& L = bv.layout();
      for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
          for (int i = 0; i < d.x; ++i) {
            const glm::vec3 got = CentralDifferences::atGridPoint(L, bv.data<std::int16_t>(), L.address(i, j, k), {i, j, k});
            auto at = [&](int x, int y, int z) {
              return float(v.value(std::clamp(x, 0, d.x - 1), std::clamp(y, 0, d.y - 1), std::clamp(z, 0, d.z - 1)));
            };
            const glm::vec3 want(0.5f * (at(i + 1, j, k) - at(i - 1, j, k)), 0.5f * (at(i, j + 1, k) - at(i, j - 1, k)),
                                 0.5f * (at(i, j, k + 1) - at(i, j, k - 1)));
            ASSERT_EQ(got, want) << "dims " << d.x << "x" << d.y << "x" << d.z << " B " << B << " at " << i << ","
                                 << j << "," << k;
          }
    }
}

}  // namespace
}  // namespace tessera::render
