// SPDX-License-Identifier: MIT
#pragma once
// Window captures on disk: binary PPM, 8 bits per channel - lossless for a capture of an 8-bit window
// (testing::captureWindow stores byte / 255), so the driver compares exactly what the window showed.
#include <filesystem>

#include "core/render/Image.h"

namespace tessera::vtkbench {

// RGB of the image (clamped to [0, 1], rounded to 8 bits). Throws util::Error when it cannot be written.
void writePpm(const render::Image& img, const std::filesystem::path& path);
// RGB / 255, alpha 1 where any channel is non-zero (as captureWindow sets it). Throws util::Error for a
// missing or malformed file.
render::Image readPpm(const std::filesystem::path& path);

}  // namespace tessera::vtkbench
