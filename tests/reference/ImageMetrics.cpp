// SPDX-License-Identifier: MIT
#include "tests/reference/ImageMetrics.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

#include "core/util/Error.h"

namespace tessera::reference {
namespace {

std::string sizeText(const render::Image& i) {
  return std::to_string(i.width) + "x" + std::to_string(i.height);
}

void requireSameSize(const render::Image& a, const render::Image& b) {
  for (const render::Image* i : {&a, &b})
    if (i->width < 0 || i->height < 0 || i->rgba.size() != std::size_t(i->width) * std::size_t(i->height) * 4)
      throw util::Error("<image metrics>", "image " + sizeText(*i),
                        "holds " + std::to_string(i->rgba.size()) + " floats, not 4 per pixel");
  if (a.width != b.width || a.height != b.height)
    throw util::Error("<image metrics>", "size",
                      "images differ in size: " + sizeText(a) + " vs " + sizeText(b));
}

double meanSquaredError(const render::Image& a, const render::Image& b) {
  requireSameSize(a, b);
  if (a.rgba.empty()) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    const double d = double(a.rgba[i]) - double(b.rgba[i]);
    sum += d * d;
  }
  return sum / double(a.rgba.size());
}

std::vector<double> luminance(const render::Image& img) {
  std::vector<double> y(std::size_t(img.width) * std::size_t(img.height));
  for (std::size_t i = 0; i < y.size(); ++i) {
    const float* p = &img.rgba[i * 4];
    y[i] = 0.299 * double(p[0]) + 0.587 * double(p[1]) + 0.114 * double(p[2]);
  }
  return y;
}

// Separable Gaussian blur, sigma 1.5, radius 5 (the 11x11 window), weights renormalised over the part
// of the window inside the image.
class GaussianWindow {
 public:
  static constexpr int kRadius = 5;
  GaussianWindow() {
    for (int k = -kRadius; k <= kRadius; ++k)
      weights_[k + kRadius] = std::exp(-double(k * k) / (2.0 * 1.5 * 1.5));
  }

  std::vector<double> blur(const std::vector<double>& src, int w, int h) const {
    std::vector<double> rows(src.size()), out(src.size());
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        double sum = 0.0, weight = 0.0;
        for (int k = -kRadius; k <= kRadius; ++k) {
          const int xx = x + k;
          if (xx < 0 || xx >= w) continue;
          sum += weights_[k + kRadius] * src[std::size_t(y) * w + xx];
          weight += weights_[k + kRadius];
        }
        rows[std::size_t(y) * w + x] = sum / weight;
      }
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        double sum = 0.0, weight = 0.0;
        for (int k = -kRadius; k <= kRadius; ++k) {
          const int yy = y + k;
          if (yy < 0 || yy >= h) continue;
          sum += weights_[k + kRadius] * rows[std::size_t(yy) * w + x];
          weight += weights_[k + kRadius];
        }
        out[std::size_t(y) * w + x] = sum / weight;
      }
    return out;
  }

 private:
  double weights_[2 * kRadius + 1];
};

}  // namespace

double rmse(const render::Image& a, const render::Image& b) {
  return std::sqrt(meanSquaredError(a, b));
}

double maxAbs(const render::Image& a, const render::Image& b) {
  requireSameSize(a, b);
  double m = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    const double d = std::abs(double(a.rgba[i]) - double(b.rgba[i]));
    if (!(d <= m)) m = d;  // NaN sticks
    if (std::isnan(m)) break;
  }
  return m;
}

double psnr(const render::Image& a, const render::Image& b) {
  const double mse = meanSquaredError(a, b);
  if (mse == 0.0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(1.0 / mse);
}

double ssim(const render::Image& a, const render::Image& b) {
  requireSameSize(a, b);
  const int w = a.width, h = a.height;
  const std::size_t n = std::size_t(w) * std::size_t(h);
  if (n == 0) return 1.0;
  const std::vector<double> x = luminance(a), y = luminance(b);
  std::vector<double> xx(n), yy(n), xy(n);
  for (std::size_t i = 0; i < n; ++i) {
    xx[i] = x[i] * x[i];
    yy[i] = y[i] * y[i];
    xy[i] = x[i] * y[i];
  }
  const GaussianWindow window;
  const std::vector<double> mx = window.blur(x, w, h), my = window.blur(y, w, h);
  const std::vector<double> exx = window.blur(xx, w, h), eyy = window.blur(yy, w, h),
                            exy = window.blur(xy, w, h);
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double sxx = exx[i] - mx[i] * mx[i], syy = eyy[i] - my[i] * my[i], sxy = exy[i] - mx[i] * my[i];
    sum += ((2.0 * mx[i] * my[i] + c1) * (2.0 * sxy + c2)) /
           ((mx[i] * mx[i] + my[i] * my[i] + c1) * (sxx + syy + c2));
  }
  return sum / double(n);
}

ImageError compare(const render::Image& a, const render::Image& b) {
  ImageError e;
  e.rmse = rmse(a, b);
  e.maxAbs = maxAbs(a, b);
  e.psnr = psnr(a, b);
  e.ssim = ssim(a, b);
  return e;
}

bool identical(const render::Image& a, const render::Image& b) {
  requireSameSize(a, b);
  return a.rgba.empty() || std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)) == 0;
}

std::size_t differingPixels(const render::Image& a, const render::Image& b, double tolerance) {
  requireSameSize(a, b);
  std::size_t count = 0;
  for (std::size_t p = 0; p < a.rgba.size(); p += 4) {
    bool differs = false;
    for (std::size_t c = p; c < p + 4; ++c)
      if (!(std::abs(double(a.rgba[c]) - double(b.rgba[c])) <= tolerance)) differs = true;
    count += differs;
  }
  return count;
}

std::string toString(const ImageError& e) {
  std::ostringstream s;
  s << "rmse " << e.rmse << ", max " << e.maxAbs << ", psnr " << e.psnr << " dB, ssim " << e.ssim;
  return s.str();
}

}  // namespace tessera::reference
