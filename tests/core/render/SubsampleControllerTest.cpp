// SPDX-License-Identifier: MIT
#include "core/render/SubsampleController.h"

#include <gtest/gtest.h>

#include <limits>

namespace tessera::render {
namespace {

TEST(SubsampleController, FullQualityWithoutABudgetOrAMeasurement) {
  SubsampleController c;
  EXPECT_EQ(c.choose(10.0, 1000, 800), 1) << "uncalibrated: render one full frame to learn from";
  c.record(1, 1000, 800, 400.0, 10.0);
  EXPECT_EQ(c.choose(0.0, 1000, 800), 1);
  EXPECT_EQ(c.choose(std::numeric_limits<double>::infinity(), 1000, 800), 1);
  EXPECT_EQ(c.choose(1e7, 1000, 800), 1);
}

TEST(SubsampleController, PicksTheSmallestFactorThatFits) {
  SubsampleController c(8);
  c.record(1, 1000, 1000, 400.0, 4.0);  // 0.4 us per ray, 4 ms fixed
  // k = 2: 100 + 4 = 104 ms, k = 3: 44.6 + 4 = 48.6 ms, k = 4: 29 ms.
  EXPECT_EQ(c.choose(150.0, 1000, 1000), 2);
  EXPECT_EQ(c.choose(60.0, 1000, 1000), 3);
  EXPECT_EQ(c.choose(35.0, 1000, 1000), 4);
  EXPECT_EQ(c.choose(1.0, 1000, 1000), 8) << "nothing fits: the largest factor";
  // The choice fits the budget with its margin, and the next finer factor would not.
  const int k = c.choose(60.0, 1000, 1000);
  EXPECT_LE(c.predictMs(k, 1000, 1000), SubsampleController::kSafety * 60.0);
  EXPECT_GT(c.predictMs(k - 1, 1000, 1000), SubsampleController::kSafety * 60.0);
}

TEST(SubsampleController, BelievesSlowFramesAtOnceAndFastOnesHalfway) {
  SubsampleController c;
  c.record(1, 100, 100, 10.0, 0.0);
  c.record(1, 100, 100, 40.0, 0.0);
  EXPECT_DOUBLE_EQ(c.predictMs(1, 100, 100), 40.0);
  c.record(1, 100, 100, 20.0, 0.0);
  EXPECT_DOUBLE_EQ(c.predictMs(1, 100, 100), 30.0);
  c.reset();
  EXPECT_FALSE(c.calibrated());
}

TEST(SubsampleController, CountsRaysOfPartialBlocks) {
  EXPECT_EQ(subsampledRays(3, 10, 7), 4u * 3u);
  EXPECT_EQ(subsampledRays(1, 10, 7), 70u);
  EXPECT_EQ(subsampledRays(16, 1, 1), 1u);
}

}  // namespace
}  // namespace tessera::render
