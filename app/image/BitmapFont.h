// SPDX-License-Identifier: MIT
#pragma once
// tessera::app::BitmapFont - a built-in 5 x 7 pixel font for the printable ASCII characters (0x20-0x7e),
// for text burned into exported images.
//
// Why our own: OpenImageIO's render_text needs a TrueType file, and Debian's OpenImageIO ships none and
// depends on none (its default font fails with "Could not set default font face"). Seven rows of five
// pixels, drawn at an integer scale, are legible from 7 px up and give the same pixels on every machine.
// A glyph sits in a cell kGlyphWidth + 1 wide (one column of spacing); lines are kLineHeight apart.
// Characters outside the printable ASCII range are drawn as '?'.
#include <cstdint>

namespace tessera::app {

struct Glyph {
  // Row r (0 = top), column c (0 = left) is set when bit (kGlyphWidth - 1 - c) of rows[r] is set.
  std::uint8_t rows[7];
  bool pixel(int column, int row) const { return (rows[row] >> (4 - column)) & 1u; }
};

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 7;
constexpr int kCellWidth = kGlyphWidth + 1;
constexpr int kLineHeight = kGlyphHeight + 3;

// The glyph of a character ('?' for anything outside 0x20-0x7e).
const Glyph& glyphFor(char c);

}  // namespace tessera::app
