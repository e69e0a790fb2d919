// SPDX-License-Identifier: MIT
#include "app/image/ImageWriter.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <string>
#include <system_error>

#include "core/util/Error.h"

namespace tessera::app {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& file, const std::string& reason) {
  throw util::Error(file.string(), "", reason);
}

// [0, 1] to [0, maxCode], rounded; NaN and negatives to 0.
template <typename T>
T quantize(double v) {
  constexpr double maxCode = double(std::numeric_limits<T>::max());
  if (!(v > 0.0)) return 0;  // also NaN
  if (v >= 1.0) return std::numeric_limits<T>::max();
  return T(std::lround(v * maxCode));
}

// RGB: the premultiplied colour over the background (a gradient from `background` at the bottom row
// to `top` at the top one, when given).
template <typename T>
std::vector<T> composited(const render::Image& image, const std::array<double, 3>& background,
                          const std::optional<std::array<double, 3>>& top) {
  std::vector<T> out;
  out.reserve(std::size_t(image.width) * std::size_t(image.height) * 3);
  const std::size_t rowValues = std::size_t(image.width) * 4;
  std::array<double, 3> under = background;
  for (std::size_t p = 0; p + 3 < image.rgba.size(); p += 4) {
    if (top && rowValues && p % rowValues == 0) {
      const double up = 1.0 - (double(p / rowValues) + 0.5) / double(image.height);  // 1 at the top
      for (int c = 0; c < 3; ++c) under[std::size_t(c)] = background[std::size_t(c)] + up * ((*top)[std::size_t(c)] - background[std::size_t(c)]);
    }
    double a = image.rgba[p + 3];
    a = a >= 0.0 ? std::min(a, 1.0) : 0.0;  // NaN counts as transparent
    for (int c = 0; c < 3; ++c)
      out.push_back(quantize<T>(double(image.rgba[p + c]) + (1.0 - a) * under[std::size_t(c)]));
  }
  return out;
}

// RGBA: colour divided by alpha (straight alpha).
template <typename T>
std::vector<T> straight(const render::Image& image) {
  std::vector<T> out;
  out.reserve(image.rgba.size());
  for (std::size_t p = 0; p + 3 < image.rgba.size(); p += 4) {
    const double a = image.rgba[p + 3];
    if (!(a > 0.0)) {  // transparent (or NaN): no colour to recover
      out.insert(out.end(), {0, 0, 0, 0});
      continue;
    }
    for (int c = 0; c < 3; ++c) out.push_back(quantize<T>(double(image.rgba[p + c]) / std::min(a, 1.0)));
    out.push_back(quantize<T>(a));
  }
  return out;
}

void requireConsistent(const fs::path& file, const render::Image& image) {
  if (image.width < 1 || image.height < 1 ||
      image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
    fail(file, "nothing to write: the image is empty or inconsistent (" + std::to_string(image.width) + "x" +
                   std::to_string(image.height) + ", " + std::to_string(image.rgba.size()) + " floats)");
}

void writeWithOiio(const fs::path& file, int width, int height, int channels, OIIO::TypeDesc type,
                   const void* pixels, bool unassociatedAlpha, const ImageWriteOptions& options) {
  const std::string name = file.string();
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(name);
  if (!out) fail(file, "OpenImageIO has no writer for this file: " + OIIO::geterror());
  OIIO::ImageSpec spec(width, height, channels, type);
  spec.alpha_channel = channels == 4 ? 3 : -1;
  // Our PNG pixels are already straight alpha: OpenImageIO must not divide them by alpha again.
  if (unassociatedAlpha) spec.attribute("oiio:UnassociatedAlpha", 1);
  for (const auto& [name, text] : options.attributes) spec.attribute(name, text);
  if (!out->open(name, spec)) fail(file, "cannot open for writing: " + out->geterror());
  if (!out->write_image(type, pixels)) {
    const std::string reason = out->geterror();
    out->close();
    fail(file, "cannot write the pixels: " + reason);
  }
  if (!out->close()) fail(file, "cannot finish the file: " + out->geterror());
}

void appendLittleEndian(std::string& bytes, float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, sizeof u);
  for (int b = 0; b < 4; ++b) bytes.push_back(char((u >> (8 * b)) & 0xffu));
}

float readFloat(const unsigned char* p, bool littleEndian) {
  std::uint32_t u = 0;
  for (int b = 0; b < 4; ++b) u |= std::uint32_t(p[littleEndian ? b : 3 - b]) << (8 * b);
  float v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

// The header's whitespace-separated tokens after the magic number.
class HeaderReader {
 public:
  HeaderReader(const fs::path& file, const std::string& bytes) : file_(file), bytes_(bytes) {}
  std::size_t pos = 2;

  std::string_view token(const char* what) {
    while (pos < bytes_.size() && isSpace(bytes_[pos])) ++pos;
    const std::size_t start = pos;
    while (pos < bytes_.size() && !isSpace(bytes_[pos]) && pos - start < 64) ++pos;
    if (pos == start) fail(file_, std::string("truncated header: missing the ") + what);
    return std::string_view(bytes_).substr(start, pos - start);
  }
  int dimension(const char* what) {
    const std::string_view t = token(what);
    int v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size() || v < 1 || v > (1 << 20))
      fail(file_,
           std::string("bad ") + what + " '" + std::string(t) + "' (expected an integer in [1, 2^20])");
    return v;
  }
  double scale() {
    const std::string_view t = token("scale");
    double v = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size() || v == 0.0 || !std::isfinite(v))
      fail(file_,
           "bad scale '" + std::string(t) + "' (expected a non-zero number; its sign gives the byte order)");
    return v;
  }

 private:
  const fs::path& file_;
  const std::string& bytes_;
};

}  // namespace

std::optional<ImageFormat> imageFormatFor(const fs::path& file) {
  std::string ext = file.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".png") return ImageFormat::Png;
  if (ext == ".tif" || ext == ".tiff") return ImageFormat::Tiff;
  if (ext == ".exr") return ImageFormat::Exr;
  if (ext == ".pfm") return ImageFormat::Pfm;
  return std::nullopt;
}

std::vector<fs::path> writeImage(const fs::path& file, const render::Image& image,
                                 const ImageWriteOptions& options) {
  const std::optional<ImageFormat> format = imageFormatFor(file);
  if (!format)
    fail(file, "unknown image format '" + file.extension().string() +
                   "' (expected .png, .tif, .tiff, .exr or .pfm)");
  switch (*format) {
    case ImageFormat::Png:
      writePng(file, image, options);
      return {file};
    case ImageFormat::Tiff:
      writeTiff(file, image, options);
      return {file};
    case ImageFormat::Exr:
      writeExr(file, image, options);
      return {file};
    case ImageFormat::Pfm:
      if (!options.attributes.empty())
        fail(file, "a PFM file cannot hold metadata (write .png, .tif or .exr to keep the attributes)");
      writePfm(file, image);
      return {file, alphaSidecarPath(file)};
  }
  return {};
}

std::vector<std::uint8_t> toRgb8(const render::Image& image, const std::array<double, 3>& background,
                                 const std::optional<std::array<double, 3>>& top) {
  return composited<std::uint8_t>(image, background, top);
}
std::vector<std::uint8_t> toStraightRgba8(const render::Image& image) {
  return straight<std::uint8_t>(image);
}
std::vector<std::uint16_t> toRgb16(const render::Image& image, const std::array<double, 3>& background,
                                   const std::optional<std::array<double, 3>>& top) {
  return composited<std::uint16_t>(image, background, top);
}
std::vector<std::uint16_t> toStraightRgba16(const render::Image& image) {
  return straight<std::uint16_t>(image);
}

void writePng(const fs::path& file, const render::Image& image, const ImageWriteOptions& options) {
  requireConsistent(file, image);
  const OIIO::TypeDesc type = OIIO::TypeDesc::UINT8;
  if (options.alpha)
    writeWithOiio(file, image.width, image.height, 4, type, toStraightRgba8(image).data(), true, options);
  else
    writeWithOiio(file, image.width, image.height, 3, type, toRgb8(image, options.background, options.backgroundTop).data(), false,
                  options);
}

void writeTiff(const fs::path& file, const render::Image& image, const ImageWriteOptions& options) {
  requireConsistent(file, image);
  const OIIO::TypeDesc type = OIIO::TypeDesc::UINT16;
  if (options.alpha)
    writeWithOiio(file, image.width, image.height, 4, type, toStraightRgba16(image).data(), true, options);
  else
    writeWithOiio(file, image.width, image.height, 3, type, toRgb16(image, options.background, options.backgroundTop).data(), false,
                  options);
}

void writeExr(const fs::path& file, const render::Image& image, const ImageWriteOptions& options) {
  requireConsistent(file, image);
  writeWithOiio(file, image.width, image.height, 4, OIIO::TypeDesc::FLOAT, image.rgba.data(), false, options);
}

fs::path alphaSidecarPath(const fs::path& file) {
  fs::path sidecar = file;
  sidecar.replace_extension(".alpha.pfm");
  return sidecar;
}

void writePfm(const fs::path& file, const render::Image& image) {
  requireConsistent(file, image);
  PfmImage rgb{image.width, image.height, 3, {}}, alpha{image.width, image.height, 1, {}};
  rgb.data.reserve(std::size_t(image.width) * std::size_t(image.height) * 3);
  alpha.data.reserve(std::size_t(image.width) * std::size_t(image.height));
  for (std::size_t p = 0; p < image.rgba.size(); p += 4) {
    rgb.data.insert(rgb.data.end(), {image.rgba[p], image.rgba[p + 1], image.rgba[p + 2]});
    alpha.data.push_back(image.rgba[p + 3]);
  }
  writePfmFile(file, rgb);
  writePfmFile(alphaSidecarPath(file), alpha);
}

void writeDepthPfm(const fs::path& file, const render::Image& image) {
  if (image.width < 1 || image.height < 1 ||
      image.depth.size() != std::size_t(image.width) * std::size_t(image.height))
    fail(file, "nothing to write: the image has no depth channel");
  writePfmFile(file, PfmImage{image.width, image.height, 1, image.depth});
}

void writePfmFile(const fs::path& file, const PfmImage& pfm) {
  if ((pfm.channels != 1 && pfm.channels != 3) || pfm.width < 1 || pfm.height < 1 ||
      pfm.data.size() != std::size_t(pfm.width) * std::size_t(pfm.height) * std::size_t(pfm.channels))
    fail(file, "cannot write a PFM of " + std::to_string(pfm.width) + "x" + std::to_string(pfm.height) + "x" +
                   std::to_string(pfm.channels) + " from " + std::to_string(pfm.data.size()) + " floats");
  std::string bytes = std::string(pfm.channels == 3 ? "PF" : "Pf") + "\n" + std::to_string(pfm.width) + " " +
                      std::to_string(pfm.height) + "\n-1.0\n";
  bytes.reserve(bytes.size() + pfm.data.size() * 4);
  const std::size_t rowFloats = std::size_t(pfm.width) * std::size_t(pfm.channels);
  for (int y = pfm.height - 1; y >= 0; --y)  // PFM stores the bottom row first
    for (std::size_t i = 0; i < rowFloats; ++i)
      appendLittleEndian(bytes, pfm.data[std::size_t(y) * rowFloats + i]);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) fail(file, std::string("cannot open for writing: ") + std::strerror(errno));
  out.write(bytes.data(), std::streamsize(bytes.size()));
  out.close();
  if (!out) fail(file, std::string("write error: ") + std::strerror(errno));
}

PfmImage readPfm(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, std::string("cannot open: ") + std::strerror(errno));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) fail(file, "read error");
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != 'F' && bytes[1] != 'f'))
    fail(file, "not a PFM file (expected 'PF' or 'Pf' at the start)");
  PfmImage pfm;
  pfm.channels = bytes[1] == 'F' ? 3 : 1;
  HeaderReader header(file, bytes);
  pfm.width = header.dimension("width");
  pfm.height = header.dimension("height");
  const bool littleEndian = header.scale() < 0.0;
  if (header.pos >= bytes.size() || !isSpace(bytes[header.pos]))
    fail(file, "truncated header: expected one whitespace character after the scale");
  const std::size_t offset = header.pos + 1;
  const std::size_t count = std::size_t(pfm.width) * std::size_t(pfm.height) * std::size_t(pfm.channels);
  const std::size_t available = bytes.size() - offset;
  if (available != count * 4)
    fail(file, (available < count * 4 ? "truncated: " : "trailing data: ") + std::to_string(available) +
                   " bytes of pixels at offset " + std::to_string(offset) + ", expected " +
                   std::to_string(count * 4));
  pfm.data.resize(count);
  const auto* src = reinterpret_cast<const unsigned char*>(bytes.data() + offset);
  const std::size_t rowFloats = std::size_t(pfm.width) * std::size_t(pfm.channels);
  for (int fileRow = 0; fileRow < pfm.height; ++fileRow) {
    const std::size_t y = std::size_t(pfm.height - 1 - fileRow);
    for (std::size_t i = 0; i < rowFloats; ++i)
      pfm.data[y * rowFloats + i] = readFloat(src + (std::size_t(fileRow) * rowFloats + i) * 4, littleEndian);
  }
  return pfm;
}

render::Image readPfmPair(const fs::path& file) {
  const PfmImage rgb = readPfm(file);
  const fs::path sidecar = alphaSidecarPath(file);
  const PfmImage alpha = readPfm(sidecar);
  if (rgb.channels != 3) fail(file, "expected a colour PFM ('PF')");
  if (alpha.channels != 1) fail(sidecar, "expected a greyscale PFM ('Pf') holding alpha");
  if (alpha.width != rgb.width || alpha.height != rgb.height)
    fail(sidecar, "is " + std::to_string(alpha.width) + "x" + std::to_string(alpha.height) +
                      ", the colour file " + std::to_string(rgb.width) + "x" + std::to_string(rgb.height));
  render::Image image(rgb.width, rgb.height);
  for (std::size_t p = 0; p < alpha.data.size(); ++p) {
    for (int c = 0; c < 3; ++c) image.rgba[p * 4 + c] = rgb.data[p * 3 + c];
    image.rgba[p * 4 + 3] = alpha.data[p];
  }
  return image;
}

}  // namespace tessera::app
