// SPDX-License-Identifier: MIT
#pragma once
// Writing rendered frames (render::Image: premultiplied float RGBA, rows from the top) to files.
//
//   .png  8-bit, through OpenImageIO. Default: RGB, the premultiplied colour composited over a background
//         (C + (1 - A) * background). With `alpha`: straight (un-premultiplied) RGBA, colour C / A where
//         A > 0 and 0 where A == 0, clamped to [0, 1]. Values are written as they are (no sRGB encoding).
//   .tif / .tiff  16-bit (uint16) TIFF through OpenImageIO, zip-compressed, with the same two choices as
//         PNG: RGB over the background, or straight RGBA (marked as unassociated alpha in the file).
//   .exr  float32 RGBA, premultiplied (OpenEXR's convention), exactly the image's values, through
//         OpenImageIO; never half.
//   .pfm  our own writer, because the format is trivial and exact: a 'PF' colour file with the
//         premultiplied RGB and a 'Pf' greyscale sidecar <name>.alpha.pfm with alpha, both float32
//         little-endian (scale -1.0) with rows from bottom to top as the format requires. Together they
//         hold the premultiplied RGBA bit for bit; readPfm / readPfmPair read them back (tests).
// A depth channel can be written as a 'Pf' file as well (+infinity where no sample contributed).
// Metadata: ImageWriteOptions::attributes go to OpenImageIO as string attributes under the names given
// (PNG: tEXt chunks; EXR: string attributes; TIFF: only the names TIFF has tags for, such as
// ImageDescription, DocumentName, Software - OpenImageIO drops any other name there). PFM holds none.
// Every failure (unknown extension, unwritable folder, codec error, malformed PFM) is util::Error naming
// the file.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/render/Image.h"

namespace tessera::app {

enum class ImageFormat { Png, Tiff, Exr, Pfm };

// The format a file name asks for (its extension, any case); nullopt when it is none of ours.
std::optional<ImageFormat> imageFormatFor(const std::filesystem::path& file);

struct ImageWriteOptions {
  std::array<double, 3> background{0.0, 0.0, 0.0};  // PNG / TIFF without alpha only
  // With it, a vertical gradient from `background` at the bottom to this at the top instead (VTK's
  // gradient background: Background below, Background2 above), linear over the rows' centres.
  std::optional<std::array<double, 3>> backgroundTop;
  bool alpha = false;  // PNG / TIFF: straight RGBA instead of RGB over the background
  // (OpenImageIO attribute name, text) pairs written with the pixels; a PFM refuses them (util::Error).
  std::vector<std::pair<std::string, std::string>> attributes;
};

// Writes the image in the format of the file's extension; returns every file written (main file first:
// a PFM brings its alpha sidecar).
std::vector<std::filesystem::path> writeImage(const std::filesystem::path& file, const render::Image& image,
                                              const ImageWriteOptions& options = {});

void writePng(const std::filesystem::path& file, const render::Image& image,
              const ImageWriteOptions& options);
void writeTiff(const std::filesystem::path& file, const render::Image& image,
               const ImageWriteOptions& options);
void writeExr(const std::filesystem::path& file, const render::Image& image,
              const ImageWriteOptions& options = {});
// Writes file ('PF', premultiplied RGB) and alphaSidecarPath(file) ('Pf', alpha).
void writePfm(const std::filesystem::path& file, const render::Image& image);
// A 'Pf' file of the depth channel.
void writeDepthPfm(const std::filesystem::path& file, const render::Image& image);
// out.pfm -> out.alpha.pfm
std::filesystem::path alphaSidecarPath(const std::filesystem::path& file);

// The pixels writePng (8-bit) and writeTiff (16-bit) hand to OpenImageIO, row-major from the top: RGB
// over the background, or straight RGBA; values in [0, 1] map to [0, 255] or [0, 65535], rounded.
std::vector<std::uint8_t> toRgb8(const render::Image& image, const std::array<double, 3>& background,
                                 const std::optional<std::array<double, 3>>& top = std::nullopt);
std::vector<std::uint8_t> toStraightRgba8(const render::Image& image);
std::vector<std::uint16_t> toRgb16(const render::Image& image, const std::array<double, 3>& background,
                                   const std::optional<std::array<double, 3>>& top = std::nullopt);
std::vector<std::uint16_t> toStraightRgba16(const render::Image& image);

// One PFM file: 1 ('Pf') or 3 ('PF') interleaved float channels, rows from the top in memory.
struct PfmImage {
  int width = 0, height = 0, channels = 0;
  std::vector<float> data;
};
void writePfmFile(const std::filesystem::path& file, const PfmImage& pfm);
// Reads either byte order (the sign of the scale); rejects malformed or truncated files.
PfmImage readPfm(const std::filesystem::path& file);
// The pair written by writePfm back as an image (depth left at +infinity).
render::Image readPfmPair(const std::filesystem::path& file);

}  // namespace tessera::app
