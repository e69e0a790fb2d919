// SPDX-License-Identifier: MIT
// The built-in font: a glyph for every printable ASCII character, all different, within 5 x 7.
#include "app/image/BitmapFont.h"

#include <gtest/gtest.h>

#include <map>
#include <vector>

namespace tessera::app {
namespace {

std::vector<std::uint8_t> bits(const Glyph& g) {
  return {g.rows, g.rows + kGlyphHeight};
}

TEST(BitmapFont, EveryPrintableCharacterHasItsOwnGlyph) {
  std::map<std::vector<std::uint8_t>, char> seen;
  for (int c = 0x21; c <= 0x7e; ++c) {
    const Glyph& g = glyphFor(char(c));
    int lit = 0;
    for (int row = 0; row < kGlyphHeight; ++row) {
      EXPECT_EQ(g.rows[row] >> kGlyphWidth, 0) << "'" << char(c) << "' row " << row << " is wider than 5";
      for (int col = 0; col < kGlyphWidth; ++col) lit += g.pixel(col, row);
    }
    EXPECT_GT(lit, 0) << "'" << char(c) << "' is blank";
    const auto [it, inserted] = seen.emplace(bits(g), char(c));
    EXPECT_TRUE(inserted) << "'" << char(c) << "' looks like '" << it->second << "'";
  }
  for (int row = 0; row < kGlyphHeight; ++row) EXPECT_EQ(glyphFor(' ').rows[row], 0);
}

TEST(BitmapFont, OtherCharactersShowAsQuestionMark) {
  EXPECT_EQ(&glyphFor('\n'), &glyphFor('?'));
  EXPECT_EQ(&glyphFor(char(0xc3)), &glyphFor('?'));  // a UTF-8 lead byte
  EXPECT_EQ(&glyphFor(char(0x7f)), &glyphFor('?'));
}

TEST(BitmapFont, ShapesAreTheIntendedOnes) {
  // 'T': a full top bar and the middle column below it.
  const Glyph& t = glyphFor('T');
  for (int col = 0; col < kGlyphWidth; ++col) EXPECT_TRUE(t.pixel(col, 0));
  for (int row = 1; row < kGlyphHeight; ++row)
    for (int col = 0; col < kGlyphWidth; ++col) EXPECT_EQ(t.pixel(col, row), col == 2) << row << "," << col;
  // 'L': the left column and the bottom bar.
  const Glyph& l = glyphFor('L');
  for (int row = 0; row < kGlyphHeight; ++row)
    for (int col = 0; col < kGlyphWidth; ++col)
      EXPECT_EQ(l.pixel(col, row), col == 0 || row == kGlyphHeight - 1) << row << "," << col;
}

}  // namespace
}  // namespace tessera::app
