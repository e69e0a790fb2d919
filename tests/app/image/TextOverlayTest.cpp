// SPDX-License-Identifier: MIT
// Text burned into a frame: extent, scale, ink over an outline, opaque, clipped at the borders.
#include "app/image/TextOverlay.h"

#include <gtest/gtest.h>

#include "app/image/BitmapFont.h"
#include "core/util/Error.h"

namespace tessera::app {
namespace {

using render::Image;

int countAlpha(const Image& img) {
  int n = 0;
  for (std::size_t p = 3; p < img.rgba.size(); p += 4) n += img.rgba[p] > 0.0f;
  return n;
}

TEST(TextOverlay, ExtentCountsCellsLinesAndOutline) {
  EXPECT_EQ(measureText({}, 3).width, 0);
  EXPECT_EQ(measureText({""}, 3).height, 0);
  const TextExtent one = measureText({"Ab"}, 1);
  EXPECT_EQ(one.width, 2 * kCellWidth - 1 + 2);
  EXPECT_EQ(one.height, kGlyphHeight + 2);
  const TextExtent two = measureText({"Ab", "wide line"}, 3);
  EXPECT_EQ(two.width, 3 * (9 * kCellWidth - 1 + 2));
  EXPECT_EQ(two.height, 3 * (kLineHeight + kGlyphHeight + 2));
}

TEST(TextOverlay, InkSitsOnAnOpaqueOutlineInsideTheExtent) {
  Image img(40, 20);
  TextStyle style;
  style.scale = 2;
  style.colour = {1.0f, 0.5f, 0.25f};
  drawText(img, 3, 4, {"I"}, style);
  const TextExtent e = measureText({"I"}, 2);
  int ink = 0, outline = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const float* p = img.pixel(x, y);
      const bool inside = x >= 3 && x < 3 + e.width && y >= 4 && y < 4 + e.height;
      if (!inside) {
        EXPECT_EQ(p[3], 0.0f) << x << "," << y;
        continue;
      }
      if (p[3] == 0.0f) continue;
      EXPECT_EQ(p[3], 1.0f);
      if (p[0] == 1.0f && p[1] == 0.5f && p[2] == 0.25f)
        ++ink;
      else if (p[0] == 0.0f && p[1] == 0.0f && p[2] == 0.0f)
        ++outline;
      else
        ADD_FAILURE() << "unexpected colour at " << x << "," << y;
    }
  // 'I': 3 + 5 + 3 font pixels of ink (top bar, stem, bottom bar), each 2 x 2 image pixels.
  EXPECT_EQ(ink, (3 + 5 + 3) * 4);
  EXPECT_GT(outline, ink);
  // The ink's top-left: the outline margin (1 font pixel) in, then 'I''s top bar starts at column 1.
  EXPECT_EQ(img.pixel(3 + 2 + 2, 4 + 2)[0], 1.0f);
}

TEST(TextOverlay, ClipsAtTheBorders) {
  Image img(8, 8);
  drawText(img, -5, 5, {"Clipped text"}, TextStyle{});
  EXPECT_GT(countAlpha(img), 0);
  EXPECT_THROW(drawText(img, 0, 0, {"x"}, TextStyle{0}), util::Error);
}

}  // namespace
}  // namespace tessera::app
