// SPDX-License-Identifier: MIT
#pragma once
// tessera::volume::ValueBins - how scalar values map to the bins the transfer tables are sampled at.
//
// Integer volumes get one bin per integer value over the volume's range (exact for transfer functions
// with integer control points); float volumes get 4096 bins over their finite range. position(s) is the
// continuous bin coordinate (tables interpolate linearly between bins). Min-max octree nodes and cells
// store ranges as the bin intervals of every table entry that linear table interpolation of a value in
// the range can read with non-zero weight:
//  * integer volumes: [position(lo), position(hi)], exactly - positions are integers, and every
//    trilinear sample of values in [lo, hi] lies in [lo, hi] (a + f (b - a) with the difference of two
//    integer-valued floats exact never leaves [a, b]), so it reads entries floor(x) and, with non-zero
//    weight only when x is not an integer, floor(x) + 1 <= position(hi);
//  * float volumes: widened by one ulp of float rounding either side: [floor(lo) - 1, floor(hi) + 2],
//    clamped.
// Fixed per volume, so a transfer-function change never touches the octree.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/volume/VoxelType.h"

namespace tessera::volume {

struct ValueBins {
  double minValue = 0.0;
  double scale = 1.0;  // bins per data unit
  int count = 1;
  int lowMargin = 1, highMargin = 2;  // bins added below and above a range (0 for integer volumes)

  static ValueBins forRange(VoxelType type, double lo, double hi) {
    ValueBins b;
    b.minValue = lo;
    if (type == VoxelType::Float32) {
      b.count = 4096;
      b.scale = hi > lo ? (b.count - 1) / (hi - lo) : 0.0;
    } else {
      b.count = std::max(2, int(std::llround(hi - lo)) + 1);
      b.scale = 1.0;
      b.lowMargin = b.highMargin = 0;
    }
    return b;
  }
  // Data value of bin i.
  double value(int i) const { return scale > 0.0 ? minValue + i / scale : minValue; }
  float position(float s) const {
    return std::clamp((s - float(minValue)) * float(scale), 0.0f, float(count - 1));
  }
  // Conservative bin interval of every table entry a value in [lo, hi] can read.
  std::uint16_t lowBin(float lo) const { return std::uint16_t(std::max(0, int(position(lo)) - lowMargin)); }
  std::uint16_t highBin(float hi) const { return std::uint16_t(std::min(count - 1, int(position(hi)) + highMargin)); }
};

}  // namespace tessera::volume
