// SPDX-License-Identifier: MIT
#pragma once
// tessera::volume::ValueBins - how scalar values map to the bins the transfer tables are sampled at.
//
// Integer volumes get one bin per integer value over the volume's range (exact for transfer functions
// with integer control points); float volumes get 4096 bins over their finite range. position(s) is the
// continuous bin coordinate (tables interpolate linearly between bins). Min-max octree nodes and cells
// store ranges as bin intervals widened so that every value that linear table interpolation inside the
// range can touch is covered, including one ulp of float rounding either side: [floor(lo) - 1,
// floor(hi) + 2], clamped. Fixed per volume, so a transfer-function change never touches the octree.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/volume/VoxelType.h"

namespace tessera::volume {

struct ValueBins {
  double minValue = 0.0;
  double scale = 1.0;  // bins per data unit
  int count = 1;

  static ValueBins forRange(VoxelType type, double lo, double hi) {
    ValueBins b;
    b.minValue = lo;
    if (type == VoxelType::Float32) {
      b.count = 4096;
      b.scale = hi > lo ? (b.count - 1) / (hi - lo) : 0.0;
    } else {
      b.count = std::max(2, int(std::llround(hi - lo)) + 1);
      b.scale = 1.0;
    }
    return b;
  }
  // Data value of bin i.
  double value(int i) const { return scale > 0.0 ? minValue + i / scale : minValue; }
  float position(float s) const {
    return std::clamp((s - float(minValue)) * float(scale), 0.0f, float(count - 1));
  }
  // Conservative bin interval of every table entry a value in [lo, hi] can read.
  std::uint16_t lowBin(float lo) const { return std::uint16_t(std::max(0, int(position(lo)) - 1)); }
  std::uint16_t highBin(float hi) const { return std::uint16_t(std::min(count - 1, int(position(hi)) + 2)); }
};

}  // namespace tessera::volume
