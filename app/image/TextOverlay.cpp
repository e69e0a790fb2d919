// SPDX-License-Identifier: MIT
#include "app/image/TextOverlay.h"

#include <algorithm>
#include <cstdint>

#include "app/image/BitmapFont.h"
#include "core/util/Error.h"

namespace tessera::app {
namespace {

enum : std::uint8_t { kEmpty = 0, kOutline = 1, kInk = 2 };

// The block at font resolution: glyph pixels as kInk, their 8-neighbours as kOutline, one font pixel of
// margin on every side for the outline.
struct Mask {
  int width = 0, height = 0;
  std::vector<std::uint8_t> cells;
  std::uint8_t& at(int x, int y) { return cells[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

std::size_t longestLine(const std::vector<std::string>& lines) {
  std::size_t n = 0;
  for (const std::string& line : lines) n = std::max(n, line.size());
  return n;
}

// Font-resolution size of the block (margin included), 0 x 0 when there is nothing to draw.
TextExtent fontExtent(const std::vector<std::string>& lines) {
  const std::size_t columns = longestLine(lines);
  if (columns == 0) return {};
  return {int(columns) * kCellWidth - 1 + 2, (int(lines.size()) - 1) * kLineHeight + kGlyphHeight + 2};
}

Mask layout(const std::vector<std::string>& lines) {
  const TextExtent e = fontExtent(lines);
  Mask m{e.width, e.height, std::vector<std::uint8_t>(std::size_t(e.width) * std::size_t(e.height), kEmpty)};
  for (std::size_t l = 0; l < lines.size(); ++l)
    for (std::size_t i = 0; i < lines[l].size(); ++i) {
      const Glyph& g = glyphFor(lines[l][i]);
      const int x0 = 1 + int(i) * kCellWidth, y0 = 1 + int(l) * kLineHeight;
      for (int row = 0; row < kGlyphHeight; ++row)
        for (int col = 0; col < kGlyphWidth; ++col) {
          if (!g.pixel(col, row)) continue;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              std::uint8_t& c = m.at(x0 + col + dx, y0 + row + dy);
              if (c == kEmpty) c = kOutline;
            }
          m.at(x0 + col, y0 + row) = kInk;
        }
    }
  return m;
}

}  // namespace

TextExtent measureText(const std::vector<std::string>& lines, int scale) {
  const TextExtent e = fontExtent(lines);
  return {e.width * scale, e.height * scale};
}

void drawText(render::Image& image, int x, int y, const std::vector<std::string>& lines,
              const TextStyle& style) {
  if (style.scale < 1)
    throw util::Error("<text>", "scale", "must be at least 1, got " + std::to_string(style.scale));
  Mask m = layout(lines);
  const int s = style.scale;
  for (int my = 0; my < m.height; ++my)
    for (int mx = 0; mx < m.width; ++mx) {
      const std::uint8_t c = m.at(mx, my);
      if (c == kEmpty) continue;
      const std::array<float, 3>& rgb = c == kInk ? style.colour : style.outline;
      for (int py = y + my * s; py < y + (my + 1) * s; ++py) {
        if (py < 0 || py >= image.height) continue;
        for (int px = x + mx * s; px < x + (mx + 1) * s; ++px) {
          if (px < 0 || px >= image.width) continue;
          float* p = image.pixel(px, py);
          p[0] = rgb[0];
          p[1] = rgb[1];
          p[2] = rgb[2];
          p[3] = 1.0f;
        }
      }
    }
}

}  // namespace tessera::app
