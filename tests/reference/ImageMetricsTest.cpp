// SPDX-License-Identifier: MIT
#include "tests/reference/ImageMetrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/util/Error.h"

namespace tessera::reference {
namespace {

using render::Image;

Image filled(int w, int h, float r, float g, float b, float a) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = img.pixel(x, y);
      p[0] = r;
      p[1] = g;
      p[2] = b;
      p[3] = a;
    }
  return img;
}

// A smooth pattern with structure at several scales, premultiplied (rgb <= alpha).
Image pattern(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = img.pixel(x, y);
      const float a = float(0.5 + 0.5 * std::sin(0.3 * x) * std::cos(0.2 * y));
      p[0] = a * float(x) / float(w);
      p[1] = a * float(y) / float(h);
      p[2] = a * 0.5f;
      p[3] = a;
    }
  return img;
}

TEST(ImageMetrics, IdenticalImages) {
  const Image a = pattern(40, 30), b = pattern(40, 30);
  const ImageError e = compare(a, b);
  EXPECT_EQ(e.rmse, 0.0);
  EXPECT_EQ(e.maxAbs, 0.0);
  EXPECT_EQ(e.psnr, std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(e.ssim, 1.0);
  EXPECT_TRUE(identical(a, b));
  EXPECT_EQ(differingPixels(a, b), 0u);
}

TEST(ImageMetrics, KnownPerturbation) {
  // k pixels get +delta in one channel: mse = k delta^2 / (4 N).
  const int w = 16, h = 8, k = 5;
  const float delta = 0.25f;
  const Image a = filled(w, h, 0.5f, 0.25f, 0.125f, 0.5f);
  Image b = a;
  for (int i = 0; i < k; ++i) b.pixel(3 * i, i)[1] += delta;
  const double mse = k * double(delta) * delta / (4.0 * w * h);
  EXPECT_DOUBLE_EQ(rmse(a, b), std::sqrt(mse));
  EXPECT_DOUBLE_EQ(maxAbs(a, b), delta);
  EXPECT_DOUBLE_EQ(psnr(a, b), 10.0 * std::log10(1.0 / mse));
  EXPECT_FALSE(identical(a, b));
  EXPECT_EQ(differingPixels(a, b), std::size_t(k));
  EXPECT_EQ(differingPixels(a, b, 0.3), 0u) << "within tolerance";
  EXPECT_LT(ssim(a, b), 1.0);
  EXPECT_DOUBLE_EQ(rmse(a, b), rmse(b, a));
  EXPECT_DOUBLE_EQ(ssim(a, b), ssim(b, a));
}

TEST(ImageMetrics, UniformOffset) {
  // Flat images: all variances vanish, so SSIM is the luminance term (2 x y + C1) / (x^2 + y^2 + C1).
  const double x = 0.25, y = 0.375, c1 = 1e-4;
  const Image a = filled(13, 7, float(x), float(x), float(x), 1.0f);
  const Image b = filled(13, 7, float(y), float(y), float(y), 1.0f);
  EXPECT_DOUBLE_EQ(rmse(a, b), std::sqrt(3.0 / 4.0) * (y - x)) << "alpha channels agree";
  EXPECT_NEAR(psnr(a, b), -10.0 * std::log10(0.75 * (y - x) * (y - x)), 1e-12);
  EXPECT_NEAR(ssim(a, b), (2 * x * y + c1) / (x * x + y * y + c1), 1e-9);
}

TEST(ImageMetrics, SsimSeesStructure) {
  const Image a = pattern(64, 48);
  Image noisy = a, inverted = a;
  unsigned state = 12345;
  for (float& v : noisy.rgba) {
    state = state * 1664525u + 1013904223u;
    v += 0.02f * (float(state >> 8) / float(1u << 24) - 0.5f);
  }
  for (std::size_t i = 0; i < inverted.rgba.size(); ++i)
    if (i % 4 != 3) inverted.rgba[i] = inverted.rgba[i + (3 - i % 4)] - inverted.rgba[i];
  const double sNoisy = ssim(a, noisy), sInverted = ssim(a, inverted);
  EXPECT_GT(sNoisy, 0.9);
  EXPECT_LT(sNoisy, 1.0);
  EXPECT_LT(sInverted, sNoisy);
}

TEST(ImageMetrics, TinyImagesAndSignedZero) {
  const Image a = filled(1, 1, 0.0f, 0.0f, 0.0f, 0.0f);
  const Image b = filled(1, 1, -0.0f, 0.0f, 0.0f, 0.0f);
  EXPECT_FALSE(identical(a, b)) << "bit comparison";
  EXPECT_EQ(rmse(a, b), 0.0);
  EXPECT_EQ(differingPixels(a, b), 0u);
  EXPECT_DOUBLE_EQ(ssim(a, a), 1.0);
  EXPECT_DOUBLE_EQ(ssim(pattern(3, 2), pattern(3, 2)), 1.0);
  EXPECT_TRUE(identical(Image(), Image()));
}

TEST(ImageMetrics, NonFiniteValuesAreNotHidden) {
  const Image a = pattern(8, 8);
  Image b = a;
  b.pixel(2, 3)[0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(std::isnan(maxAbs(a, b)));
  EXPECT_TRUE(std::isnan(rmse(a, b)));
  EXPECT_EQ(differingPixels(a, b), 1u);
  EXPECT_EQ(differingPixels(b, b), 1u) << "NaN never equals NaN";
  EXPECT_TRUE(identical(b, b));
}

TEST(ImageMetrics, SizeMismatchThrows) {
  const Image a(4, 4), b(4, 5);
  EXPECT_THROW(rmse(a, b), util::Error);
  EXPECT_THROW(maxAbs(a, b), util::Error);
  EXPECT_THROW(psnr(a, b), util::Error);
  EXPECT_THROW(ssim(a, b), util::Error);
  EXPECT_THROW(compare(a, b), util::Error);
  EXPECT_THROW(identical(a, b), util::Error);
  EXPECT_THROW(differingPixels(a, b), util::Error);
  Image broken(4, 4);
  broken.rgba.pop_back();
  EXPECT_THROW(rmse(a, broken), util::Error);
}

}  // namespace
}  // namespace tessera::reference
