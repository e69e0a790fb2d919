// SPDX-License-Identifier: MIT
#include "tests/bench/BenchSsim.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/util/Error.h"

namespace tessera::bench {
namespace {

cv::Mat luminance(const render::Image& img) {
  cv::Mat y(img.height, img.width, CV_64F);
  for (int j = 0; j < img.height; ++j)
    for (int i = 0; i < img.width; ++i) {
      const float* p = img.pixel(i, j);
      y.at<double>(j, i) = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
    }
  return y;
}

cv::Mat blurred(const cv::Mat& m) {
  cv::Mat out;
  cv::GaussianBlur(m, out, cv::Size(11, 11), 1.5, 1.5, cv::BORDER_REFLECT_101);
  return out;
}

}  // namespace

double ssimOpenCv(const render::Image& a, const render::Image& b) {
  if (a.width != b.width || a.height != b.height) throw util::Error("<ssim>", "", "images differ in size");
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  const cv::Mat x = luminance(a), y = luminance(b);
  const cv::Mat mx = blurred(x), my = blurred(y);
  const cv::Mat mx2 = mx.mul(mx), my2 = my.mul(my), mxy = mx.mul(my);
  const cv::Mat sx2 = blurred(x.mul(x)) - mx2, sy2 = blurred(y.mul(y)) - my2, sxy = blurred(x.mul(y)) - mxy;
  cv::Mat num = (2.0 * mxy + c1).mul(2.0 * sxy + c2), den = (mx2 + my2 + c1).mul(sx2 + sy2 + c2), map;
  cv::divide(num, den, map);
  return cv::mean(map)[0];
}

}  // namespace tessera::bench
