// SPDX-License-Identifier: MIT
#pragma once
// SSIM computed with OpenCV's primitives (cv::GaussianBlur, cv::multiply, cv::divide, cv::mean): the
// mean structural similarity of Wang et al. 2004 on the luminance Y = 0.299 R + 0.587 G + 0.114 B of the
// premultiplied colour (the image over black), 11x11 Gaussian window with sigma 1.5, C1 = 0.01^2,
// C2 = 0.03^2 for a dynamic range of 1. The same definition as reference::ssim (tests/reference/
// ImageMetrics.h, hand-written), except at the border: OpenCV's blur reflects the image there
// (BORDER_REFLECT_101) where reference::ssim cuts the window and renormalises it, so the two agree to
// about 1e-3 on rendered images and exactly on constant ones.
#include "core/render/Image.h"

namespace tessera::bench {

// Throws util::Error when the sizes differ.
double ssimOpenCv(const render::Image& a, const render::Image& b);

}  // namespace tessera::bench
