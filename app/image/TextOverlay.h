// SPDX-License-Identifier: MIT
#pragma once
// Text burned into a rendered frame (render::Image, premultiplied RGBA): anti-aliased glyphs of a real
// typeface, laid out (advances, kerning) and rasterised by FreeType, in `colour` over a halo in
// `outline`, so the text reads on any background, transparent included.
//
// The typeface is $TESSERA_FONT when set, else DejaVu Sans (Debian's fonts-dejavu-core, which the
// package depends on); text is UTF-8, so names with accents are drawn as written (a malformed byte as
// U+FFFD). A block of lines is
// laid out left-aligned, one line every lineHeight(size) pixels; its extent counts the halo. Pixels
// outside the image are clipped; the text is never wrapped. A missing or unreadable typeface is a
// util::Error naming what to install or the file.
#include <array>
#include <string>
#include <vector>

#include "core/render/Image.h"

namespace tessera::app {

struct TextStyle {
  int size = 20;  // the typeface's nominal height in image pixels (its em), >= 1
  std::array<float, 3> colour{1.0f, 1.0f, 1.0f};
  std::array<float, 3> outline{0.0f, 0.0f, 0.0f};
};

struct TextExtent {
  int width = 0, height = 0;
};

// The halo's width in pixels at a size (about a twelfth of the em, at least 1).
int haloWidth(int size);

// The pixel size of the block of lines at a size (0 x 0 for no lines or only empty ones).
TextExtent measureText(const std::vector<std::string>& lines, int size);

// Draws the block with its top-left corner (halo included) at pixel (x, y).
void drawText(render::Image& image, int x, int y, const std::vector<std::string>& lines,
              const TextStyle& style);

}  // namespace tessera::app
