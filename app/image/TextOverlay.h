// SPDX-License-Identifier: MIT
#pragma once
// Text burned into a rendered frame (render::Image, premultiplied RGBA) with the built-in BitmapFont.
//
// Each font pixel becomes a scale x scale square. Glyphs are drawn in `colour` over a one-font-pixel
// outline in `outline`, both opaque (alpha 1), so the text reads on any background, transparent
// included. A block of lines is laid out left-aligned; its extent counts the outline. Pixels outside the
// image are clipped; the text is never wrapped.
#include <array>
#include <string>
#include <vector>

#include "core/render/Image.h"

namespace tessera::app {

struct TextStyle {
  int scale = 2;  // image pixels per font pixel, >= 1
  std::array<float, 3> colour{1.0f, 1.0f, 1.0f};
  std::array<float, 3> outline{0.0f, 0.0f, 0.0f};
};

struct TextExtent {
  int width = 0, height = 0;
};

// The pixel size of the block of lines at a scale (0 x 0 for no lines or only empty ones).
TextExtent measureText(const std::vector<std::string>& lines, int scale);

// Draws the block with its top-left corner (outline included) at pixel (x, y).
void drawText(render::Image& image, int x, int y, const std::vector<std::string>& lines,
              const TextStyle& style);

}  // namespace tessera::app
