// SPDX-License-Identifier: MIT
#include "app/image/TextOverlay.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/util/Error.h"

namespace tessera::app {
namespace {

// $TESSERA_FONT, else DejaVu Sans where Debian (and other distributions) put it.
std::string typefacePath() {
  if (const char* env = std::getenv("TESSERA_FONT"); env && *env) {
    if (!std::filesystem::is_regular_file(env))
      throw util::Error(env, "", "TESSERA_FONT names no file (it should be a TrueType or OpenType font)");
    return env;
  }
  for (const char* path : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf",
                           "/usr/share/fonts/dejavu/DejaVuSans.ttf"})
    if (std::filesystem::is_regular_file(path)) return path;
  throw util::Error("<text>", "typeface",
                    "no typeface for text in images: install fonts-dejavu-core (DejaVuSans.ttf) or set TESSERA_FONT "
                    "to a TrueType font");
}

void checkSize(int size) {
  if (size < 1) throw util::Error("<text>", "size", "must be at least 1 pixel, got " + std::to_string(size));
}

// UTF-8 to code points; a malformed sequence becomes U+FFFD (the replacement character), one per byte.
std::u32string codePoints(const std::string& text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const int extra = c < 0x80 ? 0 : c >= 0xC2 && c <= 0xDF ? 1 : c >= 0xE0 && c <= 0xEF ? 2 : c >= 0xF0 && c <= 0xF4 ? 3 : -1;
    char32_t cp = extra == 0 ? c : extra == 1 ? (c & 0x1Fu) : extra == 2 ? (c & 0x0Fu) : (c & 0x07u);
    bool ok = extra >= 0 && i + std::size_t(extra) < text.size();
    for (int k = 1; ok && k <= extra; ++k) {
      const unsigned char cc = static_cast<unsigned char>(text[i + std::size_t(k)]);
      ok = (cc & 0xC0) == 0x80;
      cp = (cp << 6) | (cc & 0x3Fu);
    }
    const char32_t minimum = extra == 1 ? 0x80 : extra == 2 ? 0x800 : extra == 3 ? 0x10000 : 0;
    ok = ok && cp >= minimum && cp <= 0x10FFFF && !(cp >= 0xD800 && cp <= 0xDFFF);
    out.push_back(ok ? cp : U'\uFFFD');
    i += ok ? std::size_t(extra) + 1 : 1;
  }
  return out;
}

// One line's glyphs as coverage (0..1, anti-aliased by FreeType), `ascent + descent` rows high, the
// baseline `ascent` rows down, the first glyph's left edge at column 0.
struct LineRaster {
  int width = 0, height = 0;
  std::vector<float> coverage;
};

// A FreeType face at one pixel size.
class Typeface {
 public:
  explicit Typeface(int size) : path_(typefacePath()) {
    if (FT_Init_FreeType(&library_) != 0) throw util::Error("<text>", "FreeType", "cannot start the font engine");
    if (FT_New_Face(library_, path_.c_str(), 0, &face_) != 0) {
      FT_Done_FreeType(library_);
      throw util::Error(path_, "", "not a font FreeType can read");
    }
    if (FT_Set_Pixel_Sizes(face_, 0, FT_UInt(size)) != 0) {
      FT_Done_Face(face_);
      FT_Done_FreeType(library_);
      throw util::Error(path_, "", "cannot be drawn at " + std::to_string(size) + " pixels");
    }
    const FT_Size_Metrics& m = face_->size->metrics;
    ascent = int(std::ceil(double(m.ascender) / 64.0));
    descent = int(std::ceil(double(-m.descender) / 64.0));
    lineHeight = std::max(ascent + descent, int(std::ceil(double(m.height) / 64.0)));
  }
  ~Typeface() {
    FT_Done_Face(face_);
    FT_Done_FreeType(library_);
  }
  Typeface(const Typeface&) = delete;
  Typeface& operator=(const Typeface&) = delete;

  // Lays the line out (advances and kerning) and rasterises it; `draw` false only measures.
  LineRaster line(const std::string& text, bool draw) {
    struct Placed {
      int x, y, w, h, pitch;
      std::vector<unsigned char> pixels;
    };
    std::vector<Placed> glyphs;
    long pen = 0;  // 26.6 fixed point
    FT_UInt previous = 0;
    int left = 0, right = 0;
    for (const char32_t cp : codePoints(text)) {
      const FT_UInt index = FT_Get_Char_Index(face_, FT_ULong(cp));  // 0: the face's missing-glyph box
      if (previous && index && FT_HAS_KERNING(face_)) {
        FT_Vector k;
        if (FT_Get_Kerning(face_, previous, index, FT_KERNING_DEFAULT, &k) == 0) pen += k.x;
      }
      // Outlines only: a font's embedded bitmap strikes may be 1-bit (MONO) rows, not the 8-bit coverage read below.
      if (FT_Load_Glyph(face_, index, FT_LOAD_DEFAULT | FT_LOAD_NO_BITMAP) != 0 ||
          (draw && FT_Render_Glyph(face_->glyph, FT_RENDER_MODE_NORMAL) != 0))
        throw util::Error(path_, "", "cannot draw the character U+" + hex(cp));
      const FT_GlyphSlot g = face_->glyph;
      const int x = int(pen >> 6) + (draw ? g->bitmap_left : int(g->metrics.horiBearingX >> 6));
      const int w = draw ? int(g->bitmap.width) : int((g->metrics.width + 63) >> 6);
      left = std::min(left, x);
      right = std::max({right, x + w, int((pen + g->advance.x) >> 6)});
      if (draw && g->bitmap.width > 0 && g->bitmap.rows > 0 && g->bitmap.pixel_mode == FT_PIXEL_MODE_GRAY &&
          g->bitmap.pitch >= int(g->bitmap.width)) {
        Placed p{x, ascent - g->bitmap_top, int(g->bitmap.width), int(g->bitmap.rows), g->bitmap.pitch, {}};
        const unsigned char* src = g->bitmap.buffer;
        for (int r = 0; r < p.h; ++r) p.pixels.insert(p.pixels.end(), src + r * p.pitch, src + r * p.pitch + p.w);
        glyphs.push_back(std::move(p));
      }
      pen += g->advance.x;
      previous = index;
    }
    LineRaster out;
    out.width = right - left;
    out.height = ascent + descent;
    if (!draw) return out;
    out.coverage.assign(std::size_t(out.width) * std::size_t(out.height), 0.0f);
    for (const Placed& p : glyphs)
      for (int r = 0; r < p.h; ++r)
        for (int c = 0; c < p.w; ++c) {
          const int x = p.x - left + c, y = p.y + r;
          if (x < 0 || x >= out.width || y < 0 || y >= out.height) continue;
          float& v = out.coverage[std::size_t(y) * std::size_t(out.width) + std::size_t(x)];
          v = std::max(v, float(p.pixels[std::size_t(r * p.w + c)]) / 255.0f);
        }
    return out;
  }

  int ascent = 0, descent = 0, lineHeight = 0;

 private:
  static std::string hex(char32_t cp) {
    char text[16];
    std::snprintf(text, sizeof text, "%04X", unsigned(cp));
    return text;
  }

  std::string path_;
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
};

bool anyText(const std::vector<std::string>& lines) {
  return std::any_of(lines.begin(), lines.end(), [](const std::string& l) { return !l.empty(); });
}

}  // namespace

int haloWidth(int size) {
  return std::max(1, int(std::lround(size / 12.0)));
}

TextExtent measureText(const std::vector<std::string>& lines, int size) {
  checkSize(size);
  if (!anyText(lines)) return {};
  Typeface face(size);
  int width = 0;
  for (const std::string& line : lines)
    if (!line.empty()) width = std::max(width, face.line(line, false).width);
  const int halo = haloWidth(size);
  return {width + 2 * halo, 2 * halo + int(lines.size() - 1) * face.lineHeight + face.ascent + face.descent};
}

void drawText(render::Image& image, int x, int y, const std::vector<std::string>& lines, const TextStyle& style) {
  checkSize(style.size);
  if (!anyText(lines)) return;
  Typeface face(style.size);
  const int halo = haloWidth(style.size);
  for (std::size_t l = 0; l < lines.size(); ++l) {
    if (lines[l].empty()) continue;
    const LineRaster glyphs = face.line(lines[l], true);
    // The coverage with the halo's margin, and the halo: the coverage dilated by its width.
    const int w = glyphs.width + 2 * halo, h = glyphs.height + 2 * halo;
    OIIO::ImageBuf coverage(OIIO::ImageSpec(w, h, 1, OIIO::TypeDesc::FLOAT)), outline;
    OIIO::ImageBufAlgo::zero(coverage);
    for (int j = 0; j < glyphs.height; ++j)
      for (int i = 0; i < glyphs.width; ++i) {
        const float v = glyphs.coverage[std::size_t(j) * std::size_t(glyphs.width) + std::size_t(i)];
        if (v > 0.0f) coverage.setpixel(i + halo, j + halo, &v, 1);
      }
    if (!OIIO::ImageBufAlgo::dilate(outline, coverage, 2 * halo + 1, 2 * halo + 1))
      throw util::Error("<text>", "halo", outline.geterror());
    // Premultiplied "over": the halo in the outline colour, then the glyphs in theirs.
    const int top = y + int(l) * face.lineHeight;
    for (int j = 0; j < h; ++j) {
      const int py = top + j;
      if (py < 0 || py >= image.height) continue;
      for (int i = 0; i < w; ++i) {
        const int px = x + i;
        if (px < 0 || px >= image.width) continue;
        const float c = coverage.getchannel(i, j, 0, 0), o = outline.getchannel(i, j, 0, 0);
        if (o <= 0.0f) continue;
        float* p = image.pixel(px, py);
        for (int k = 0; k < 3; ++k) p[k] = style.outline[std::size_t(k)] * o + p[k] * (1.0f - o);
        p[3] = o + p[3] * (1.0f - o);
        for (int k = 0; k < 3; ++k) p[k] = style.colour[std::size_t(k)] * c + p[k] * (1.0f - c);
        p[3] = c + p[3] * (1.0f - c);
      }
    }
  }
}

}  // namespace tessera::app
