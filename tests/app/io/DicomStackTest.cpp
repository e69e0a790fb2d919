// SPDX-License-Identifier: MIT
// planStack: order, spacing, tilt, resampling and refusals on positions given directly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/io/DicomStack.h"
#include "core/util/Error.h"

namespace tessera::loaders {
namespace {

std::vector<StackInput> atZ(const std::vector<double>& z) {
  std::vector<StackInput> s;
  for (double v : z) {
    StackInput in;
    in.position = {0.0, 0.0, v};
    in.pixelSpacing = {0.5, 0.5};
    in.name = "z" + std::to_string(v);
    s.push_back(in);
  }
  return s;
}

TEST(DicomStack, OrdersByPositionAlongTheNormalNotByInputOrder) {
  const StackPlan p = planStack(atZ({3, 1, 0, 2}), 4, 4, "s");
  EXPECT_EQ(p.order, (std::vector<int>{2, 1, 3, 0}));
  EXPECT_EQ(p.geometry.dims, glm::ivec3(4, 4, 4));
  EXPECT_DOUBLE_EQ(p.geometry.spacing.z, 1.0);
  EXPECT_EQ(p.geometry.origin, glm::dvec3(0.0));
  EXPECT_FALSE(p.resampled);
  EXPECT_TRUE(p.warnings.empty());
}

TEST(DicomStack, FeetFirstNormalPointingDownStillSortsAlongIt) {
  // Rows along -x, columns along +y: the normal is -z, so the slice at z = 0 comes first.
  auto s = atZ({-2, 0, -1});
  for (StackInput& in : s) in.row = {-1, 0, 0};
  const StackPlan p = planStack(s, 2, 2, "s");
  EXPECT_EQ(p.order, (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(p.geometry.direction[2], glm::dvec3(0, 0, -1));
  EXPECT_DOUBLE_EQ(p.geometry.spacing.z, 1.0);
}

TEST(DicomStack, MissingSliceIsResampledOntoTheMedianGapWithAWarning) {
  const StackPlan p = planStack(atZ({0, 1, 2, 4, 5}), 2, 2, "s");
  ASSERT_TRUE(p.resampled);
  EXPECT_EQ(p.geometry.dims.z, 6);
  EXPECT_DOUBLE_EQ(p.geometry.spacing.z, 1.0);
  ASSERT_EQ(p.lower.size(), 6u);
  EXPECT_EQ(p.lower[3], 2);  // z = 3 lies between sorted inputs 2 (z 2) and 3 (z 4)
  EXPECT_DOUBLE_EQ(p.weight[3], 0.5);
  EXPECT_EQ(p.lower[4], 3);
  EXPECT_DOUBLE_EQ(p.weight[4], 0.0);
  EXPECT_NE(p.warnings.at(0).find("1 slice missing"), std::string::npos) << p.warnings[0];
}

TEST(DicomStack, IrregularGapsAreResampledAndNamed) {
  const StackPlan p = planStack(atZ({0, 1, 2, 3.5, 4.5, 5.5}), 2, 2, "s");
  ASSERT_TRUE(p.resampled);
  EXPECT_NE(p.warnings.at(0).find("varies from 1 mm to 1.5 mm"), std::string::npos) << p.warnings[0];
  EXPECT_EQ(p.geometry.dims.z, 7);  // 5.5 mm / 1 mm rounded, + 1
  EXPECT_NEAR(p.geometry.spacing.z, 5.5 / 6.0, 1e-12);
}

TEST(DicomStack, RoundingNoiseInPositionsIsNotNonUniform) {
  const StackPlan p = planStack(atZ({0, 1.0004, 1.9998, 3.0003}), 2, 2, "s");
  EXPECT_FALSE(p.resampled);
  EXPECT_NEAR(p.geometry.spacing.z, 3.0003 / 3.0, 1e-12);
}

TEST(DicomStack, GantryTiltShearsTheKAxisExactly) {
  const double tilt = 20.0 * 3.14159265358979323846 / 180.0;
  std::vector<StackInput> s = atZ({0, 2, 4, 6});
  for (StackInput& in : s) in.position.y = in.position.z * std::tan(tilt);
  const StackPlan p = planStack(s, 2, 2, "s");
  EXPECT_NEAR(p.tiltDegrees, 20.0, 1e-9);
  EXPECT_FALSE(p.resampled);
  const glm::dvec3 k = p.geometry.direction[2];
  EXPECT_NEAR(k.y, std::sin(tilt), 1e-12);
  EXPECT_NEAR(k.z, std::cos(tilt), 1e-12);
  EXPECT_NEAR(p.geometry.spacing.z, 2.0 / std::cos(tilt), 1e-12);
  // Every slice's first voxel lands on its position.
  for (int z = 0; z < 4; ++z) {
    const glm::dvec3 w = p.geometry.indexToWorld({0, 0, z});
    EXPECT_NEAR(glm::length(w - s[std::size_t(z)].position), 0.0, 1e-9);
  }
  EXPECT_NE(p.warnings.at(0).find("gantry tilt of 20.00 degrees"), std::string::npos);
}

TEST(DicomStack, ObliqueOrientationGivesTheRotatedAxes) {
  const double a = 0.5;
  std::vector<StackInput> s(3);
  const glm::dvec3 row(std::cos(a), std::sin(a), 0), col(-std::sin(a), std::cos(a), 0);
  for (int k = 0; k < 3; ++k) {
    s[std::size_t(k)].row = row;
    s[std::size_t(k)].column = col;
    s[std::size_t(k)].position = {10.0, 20.0, 1.5 * k};
    s[std::size_t(k)].pixelSpacing = {0.7, 0.9};
  }
  const StackPlan p = planStack(s, 3, 3, "s");
  EXPECT_NEAR(glm::length(p.geometry.direction[0] - row), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(p.geometry.direction[1] - col), 0.0, 1e-12);
  EXPECT_EQ(p.geometry.spacing, glm::dvec3(0.7, 0.9, 1.5));
}

void expectRefusal(const std::vector<StackInput>& s, const std::string& part) {
  try {
    planStack(s, 2, 2, "series.dcm");
    ADD_FAILURE() << "accepted";
  } catch (const util::Error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("series.dcm"), std::string::npos) << e.what();
  }
}

TEST(DicomStack, Refusals) {
  expectRefusal(atZ({0, 1, 1, 2}), "lie at the same position");
  auto mixedOrientation = atZ({0, 1, 2});
  mixedOrientation[1].row = {0, 1, 0};
  mixedOrientation[1].column = {1, 0, 0};
  expectRefusal(mixedOrientation, "different orientations");
  auto mixedSpacing = atZ({0, 1, 2});
  mixedSpacing[2].pixelSpacing = {0.6, 0.5};
  expectRefusal(mixedSpacing, "different pixel spacings");
  auto offLine = atZ({0, 1, 2, 3});
  offLine[2].position.x = 4.0;
  expectRefusal(offLine, "do not lie on one line");
  auto badIop = atZ({0, 1});
  for (auto& in : badIop) in.column = {1, 0, 0};
  expectRefusal(badIop, "perpendicular");
  auto zeroSpacing = atZ({0});
  zeroSpacing[0].pixelSpacing = {0.0, 1.0};
  expectRefusal(zeroSpacing, "Pixel Spacing");
}

TEST(DicomStack, OneFrameTakesTheSliceThickness) {
  auto s = atZ({7});
  s[0].sliceThickness = 2.5;
  const StackPlan p = planStack(s, 2, 2, "s");
  EXPECT_EQ(p.geometry.dims.z, 1);
  EXPECT_DOUBLE_EQ(p.geometry.spacing.z, 2.5);
  EXPECT_EQ(p.lower, std::vector<int>{0});
}

}  // namespace
}  // namespace tessera::loaders
