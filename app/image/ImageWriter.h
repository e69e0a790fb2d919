// SPDX-License-Identifier: MIT
#pragma once
// Writing rendered frames (render::Image: premultiplied float RGBA, rows from the top) to files.
//
//   .png  8-bit, through OpenImageIO. Default: RGB, the premultiplied colour composited over a background
//         (C + (1 - A) * background). With `alpha`: straight (un-premultiplied) RGBA, colour C / A where
//         A > 0 and 0 where A == 0, clamped to [0, 1]. Values are written as they are (no sRGB encoding).
//   .exr  float32 RGBA, premultiplied (OpenEXR's convention), exactly the image's values, through
//         OpenImageIO; never half.
//   .pfm  our own writer, because the format is trivial and exact: a 'PF' colour file with the
//         premultiplied RGB and a 'Pf' greyscale sidecar <name>.alpha.pfm with alpha, both float32
//         little-endian (scale -1.0) with rows from bottom to top as the format requires. Together they
//         hold the premultiplied RGBA bit for bit; readPfm / readPfmPair read them back (tests).
// A depth channel can be written as a 'Pf' file as well (+infinity where no sample contributed).
// Every failure (unknown extension, unwritable folder, codec error, malformed PFM) is util::Error naming
// the file.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "core/render/Image.h"

namespace tessera::app {

enum class ImageFormat { Png, Exr, Pfm };

// The format a file name asks for (its extension, any case); nullopt when it is none of ours.
std::optional<ImageFormat> imageFormatFor(const std::filesystem::path& file);

struct ImageWriteOptions {
  std::array<double, 3> background{0.0, 0.0, 0.0};  // PNG without alpha only
  bool alpha = false;                               // PNG: straight RGBA instead of RGB over background
};

// Writes the image in the format of the file's extension; returns every file written (main file first:
// a PFM brings its alpha sidecar).
std::vector<std::filesystem::path> writeImage(const std::filesystem::path& file, const render::Image& image,
                                              const ImageWriteOptions& options = {});

void writePng(const std::filesystem::path& file, const render::Image& image,
              const ImageWriteOptions& options);
void writeExr(const std::filesystem::path& file, const render::Image& image);
// Writes file ('PF', premultiplied RGB) and alphaSidecarPath(file) ('Pf', alpha).
void writePfm(const std::filesystem::path& file, const render::Image& image);
// A 'Pf' file of the depth channel.
void writeDepthPfm(const std::filesystem::path& file, const render::Image& image);
// out.pfm -> out.alpha.pfm
std::filesystem::path alphaSidecarPath(const std::filesystem::path& file);

// The 8-bit pixels writePng hands to OpenImageIO, row-major from the top: RGB over the background, or
// straight RGBA.
std::vector<std::uint8_t> toRgb8(const render::Image& image, const std::array<double, 3>& background);
std::vector<std::uint8_t> toStraightRgba8(const render::Image& image);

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
