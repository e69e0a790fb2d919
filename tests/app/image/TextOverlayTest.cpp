// SPDX-License-Identifier: MIT
// Text burned into a frame: extent and spacing, anti-aliased glyphs over an opaque halo inside the
// extent, premultiplied compositing, accented letters, scaling with the size, clipping, bad sizes and
// a missing typeface.
#include "app/image/TextOverlay.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "core/util/Error.h"

namespace tessera::app {
namespace {

using render::Image;

int countAlpha(const Image& img) {
  int n = 0;
  for (std::size_t p = 3; p < img.rgba.size(); p += 4) n += img.rgba[p] > 0.0f;
  return n;
}

TEST(TextOverlay, ExtentGrowsWithTheTextTheLinesAndTheSize) {
  EXPECT_EQ(measureText({}, 20).width, 0);
  EXPECT_EQ(measureText({""}, 20).height, 0);
  const TextExtent one = measureText({"Ab"}, 20), longer = measureText({"Ab wide line"}, 20);
  EXPECT_GT(one.width, 2 * haloWidth(20));
  EXPECT_GT(longer.width, 3 * one.width);
  EXPECT_EQ(longer.height, one.height) << "one line is as tall whatever its letters";
  EXPECT_EQ(measureText({"ace"}, 20).height, measureText({"\xC3\x89gy"}, 20).height);
  const TextExtent two = measureText({"Ab", "x"}, 20), three = measureText({"Ab", "x", "y"}, 20);
  EXPECT_GT(two.height, one.height + 20);
  EXPECT_EQ(three.height - two.height, two.height - one.height) << "evenly spaced lines";
  // Four times the size: four times the extent (to a few pixels of rounding and halo).
  const TextExtent big = measureText({"Tessera 0.1"}, 80), small = measureText({"Tessera 0.1"}, 20);
  EXPECT_NEAR(double(big.width) / small.width, 4.0, 0.25);
  EXPECT_NEAR(double(big.height) / small.height, 4.0, 0.25);
}

TEST(TextOverlay, GlyphsSitOnAnOpaqueHaloInsideTheExtent) {
  Image img(120, 60);
  TextStyle style;
  style.size = 32;
  style.colour = {1.0f, 0.5f, 0.25f};
  drawText(img, 5, 4, {"IO"}, style);
  const TextExtent e = measureText({"IO"}, 32);
  int ink = 0, halo = 0, rim = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const float* p = img.pixel(x, y);
      const bool inside = x >= 5 && x < 5 + e.width && y >= 4 && y < 4 + e.height;
      if (!inside) {
        EXPECT_EQ(p[3], 0.0f) << x << "," << y;
        continue;
      }
      if (p[3] == 0.0f) continue;
      // Premultiplied: no channel above alpha times the brightest colour.
      EXPECT_LE(p[0], p[3] * 1.0f + 1e-6f);
      EXPECT_LE(p[1], p[3] * 0.5f + 1e-6f);
      EXPECT_LE(p[2], p[3] * 0.25f + 1e-6f);
      if (p[3] < 1.0f) ++rim;  // the halo's anti-aliased edge
      else if (p[0] == 1.0f && p[1] == 0.5f && p[2] == 0.25f) ++ink;
      else if (p[0] == 0.0f && p[1] == 0.0f && p[2] == 0.0f) ++halo;
    }
  EXPECT_GT(ink, 100) << "solid glyph interiors in the text colour";
  EXPECT_GT(halo, 50) << "a black halo around them";
  EXPECT_GT(rim, 20) << "anti-aliased, not pixel steps";
}

TEST(TextOverlay, OverAnOpaquePictureStaysOpaque) {
  Image img(80, 40);
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) img.rgba[i] = img.rgba[i + 1] = img.rgba[i + 2] = img.rgba[i + 3] = 0.5f;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) img.rgba[i + 3] = 1.0f;
  drawText(img, 2, 2, {"Bone"}, TextStyle{24});
  bool changed = false;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
    EXPECT_EQ(img.rgba[i + 3], 1.0f);
    changed = changed || img.rgba[i] != 0.5f;
  }
  EXPECT_TRUE(changed);
}

TEST(TextOverlay, AccentedLettersAreDrawnAsWritten) {
  // "É" is the capital E with an acute accent above it: the same pixels where E is, more above them
  // (decoded as one code point - not two bytes, not a missing-glyph box).
  Image plain(60, 60), accented(60, 60);
  drawText(plain, 2, 2, {"E"}, TextStyle{30});
  drawText(accented, 2, 2, {"\xC3\x89"}, TextStyle{30});
  int firstInkRow = 60, inked = 0, differ = 0, above = 0;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 60; ++x)
      if (plain.pixel(x, y)[3] > 0.0f) firstInkRow = std::min(firstInkRow, y);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 60; ++x) {
      const float p = plain.pixel(x, y)[3], q = accented.pixel(x, y)[3];
      if (y >= firstInkRow + 6) {
        inked += p > 0.0f;
        differ += p != q;
      } else if (y < firstInkRow) {
        above += q > 0.0f;
      }
    }
  EXPECT_GT(inked, 100);
  EXPECT_LT(differ, inked / 20) << "the letter under the accent is the plain E";
  EXPECT_GT(above, 10) << "the accent above the capital";
  // A malformed byte is drawn as U+FFFD, not dropped.
  Image bad(40, 40);
  drawText(bad, 2, 2, {"\xFF"}, TextStyle{24});
  EXPECT_GT(countAlpha(bad), 20);
}

TEST(TextOverlay, ClipsAtTheBordersAndRefusesBadSizes) {
  Image img(8, 8);
  drawText(img, -5, 2, {"Clipped text"}, TextStyle{});
  EXPECT_GT(countAlpha(img), 0);
  EXPECT_THROW(drawText(img, 0, 0, {"x"}, TextStyle{0}), util::Error);
  EXPECT_THROW(measureText({"x"}, -3), util::Error);
}

TEST(TextOverlay, AMissingTypefaceIsAClearError) {
  ::setenv("TESSERA_FONT", "/nonexistent/font.ttf", 1);
  Image img(8, 8);
  try {
    drawText(img, 0, 0, {"x"}, TextStyle{});
    ADD_FAILURE() << "no exception";
  } catch (const util::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/font.ttf"), std::string::npos) << e.what();
  }
  ::unsetenv("TESSERA_FONT");
  EXPECT_NO_THROW(drawText(img, 0, 0, {"x"}, TextStyle{}));
}

}  // namespace
}  // namespace tessera::app
