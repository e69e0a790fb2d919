// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>

#include "core/transfer/TransferTable.h"

namespace tessera::transfer {
namespace {

TEST(TransferTable, TransparentIntervalsAreExact) {
  TransferFunction tf;
  tf.opacity = {{0, 0.0}, {499, 0.0}, {500, 0.7}, {501, 0.0}};  // one narrow peak
  const auto bins = volume::ValueBins::forRange(volume::VoxelType::Int16, -1000, 2000);
  const TransferTable t(tf, bins);
  const int peak = int(bins.position(500.0f));
  EXPECT_FALSE(t.transparent(0, bins.count - 1));
  EXPECT_FALSE(t.transparent(peak, peak));
  EXPECT_TRUE(t.transparent(0, peak - 1));
  EXPECT_TRUE(t.transparent(peak + 1, bins.count - 1));
  // Corners at 0 and 1000 HU interpolate through the peak: the cell interval must not be transparent.
  EXPECT_FALSE(t.transparent(bins.lowBin(0.0f), bins.highBin(1000.0f)));
  EXPECT_TRUE(t.transparent(2, 1));  // empty interval
}

TEST(TransferTable, StepCorrectionFollowsTheContract) {
  TransferFunction tf;
  tf.opacity = {{0, 0.5}};
  const auto bins = volume::ValueBins::forRange(volume::VoxelType::UInt8, 0, 255);
  TransferTable t(tf, bins);
  t.setStep(0.25);
  EXPECT_NEAR(t.entries()[10].a, 1.0 - std::pow(0.5, 0.25), 1e-7);
  EXPECT_FLOAT_EQ(t.rawAlpha()[10], 0.5f);
  t.setStep(2.0);
  EXPECT_NEAR(t.entries()[10].a, 0.75, 1e-7);
}

TEST(TransferTable, FloatBinsSpanTheRange) {
  const auto bins = volume::ValueBins::forRange(volume::VoxelType::Float32, -2.0, 6.0);
  EXPECT_EQ(bins.count, 4096);
  EXPECT_FLOAT_EQ(bins.position(-2.0f), 0.0f);
  EXPECT_FLOAT_EQ(bins.position(6.0f), 4095.0f);
  EXPECT_FLOAT_EQ(bins.position(100.0f), 4095.0f);  // clamped
  const auto flat = volume::ValueBins::forRange(volume::VoxelType::Float32, 3.0, 3.0);
  EXPECT_FLOAT_EQ(flat.position(3.0f), 0.0f);
}

}  // namespace
}  // namespace tessera::transfer
