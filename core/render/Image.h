// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::Image - what a frame produces.
//
// rgba: premultiplied colour and opacity, float32, 4 per pixel, rows from the top of the image.
// depth: per pixel, the ray parameter t (world units from the ray origin, see Camera.h) of the first
//        sample that contributed (composite), of the extreme sample (max / min), or of the first sample
//        (average); +infinity where nothing contributed.
#include <cstddef>
#include <limits>
#include <vector>

namespace tessera::render {

struct Image {
  int width = 0, height = 0;
  std::vector<float> rgba;
  std::vector<float> depth;

  Image() = default;
  Image(int w, int h)
      : width(w), height(h), rgba(std::size_t(w) * h * 4, 0.0f),
        depth(std::size_t(w) * h, std::numeric_limits<float>::infinity()) {}
  float* pixel(int x, int y) { return &rgba[(std::size_t(y) * width + x) * 4]; }
  const float* pixel(int x, int y) const { return &rgba[(std::size_t(y) * width + x) * 4]; }
};

}  // namespace tessera::render
