// SPDX-License-Identifier: MIT
#pragma once
// Image error metrics for accuracy measurements: a rendering against the reference renderer's image of
// the same scene (shared/DESIGN.md, "The reference renderer").
//
// Inputs are render::Image's premultiplied RGBA (float, values nominally in [0, 1]); the depth channel
// is not compared. Both images must have the same size, else util::Error. All sums are in double.
//   rmse     root mean square difference over all 4 channels of all pixels;
//   maxAbs   largest absolute channel difference;
//   psnr     10 log10(1 / mse) with peak 1.0, +infinity for identical images;
//   ssim     mean structural similarity (Wang et al. 2004) of the luminance Y = 0.299 R + 0.587 G +
//            0.114 B of the premultiplied colour: 11x11 Gaussian window (sigma 1.5), C1 = 0.01^2,
//            C2 = 0.03^2 (dynamic range 1). The window is cut at the image border and renormalised, so
//            every pixel has a value and images smaller than the window work; alpha does not enter.
// Non-finite pixel values propagate (NaN in, NaN out) rather than being hidden.
#include <cstddef>
#include <string>

#include "core/render/Image.h"

namespace tessera::reference {

struct ImageError {
  double rmse = 0.0;
  double maxAbs = 0.0;
  double psnr = 0.0;
  double ssim = 0.0;
};

double rmse(const render::Image& a, const render::Image& b);
double maxAbs(const render::Image& a, const render::Image& b);
double psnr(const render::Image& a, const render::Image& b);
double ssim(const render::Image& a, const render::Image& b);

// All four metrics at once.
ImageError compare(const render::Image& a, const render::Image& b);

// True when every rgba float has the same bits.
bool identical(const render::Image& a, const render::Image& b);

// Pixels where some channel differs by more than tolerance (NaN always counts as a difference).
std::size_t differingPixels(const render::Image& a, const render::Image& b, double tolerance = 0.0);

// "rmse 1.2e-05, max 3.1e-04, psnr 98.4 dB, ssim 0.99999" for logs and test messages.
std::string toString(const ImageError& e);

}  // namespace tessera::reference
