// SPDX-License-Identifier: MIT
#pragma once
// tessera::transfer::TransferTable - a TransferFunction sampled for the kernels.
//
// Sampled at the volume's ValueBins (one entry per integer value for integer data, 4096 for float),
// read with linear interpolation between entries. Holds per entry: colour, opacity corrected for the
// current step (RenderContract: 1 - (1 - a)^(dt / unit)) and the raw opacity (for gradient opacity,
// whose product must be corrected per sample, and for MIP / MinIP / average, which do not correct).
// A prefix count of the entries with non-zero opacity makes "is this bin interval transparent" one
// subtraction (the summed table of seed 000 section 5.2, counting instead of summing so it is exact).
// The gradient-opacity function is sampled into 1024 entries over [0, its last control point].
// Rebuilt when the transfer function changes; setStep() only redoes the corrected opacities.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/transfer/TransferFunction.h"
#include "core/volume/ValueBins.h"

namespace tessera::transfer {

struct TableEntry {
  float r, g, b, a;  // colour and step-corrected opacity
};

class TransferTable {
 public:
  TransferTable() = default;
  TransferTable(const TransferFunction& tf, const volume::ValueBins& bins);

  // Recomputes the corrected opacities for dt / unitDistance (no-op if unchanged).
  void setStep(double stepOverUnit);
  double step() const { return stepOverUnit_; }

  const volume::ValueBins& bins() const { return bins_; }
  int size() const { return int(entries_.size()); }
  const TableEntry* entries() const { return entries_.data(); }
  const float* rawAlpha() const { return raw_.data(); }

  // True when every entry in [lo, hi] has zero opacity; an empty interval (lo > hi) is transparent.
  bool transparent(int lo, int hi) const { return lo > hi || visible_[hi + 1] == visible_[lo]; }
  bool fullyTransparent() const { return visible_.back() == 0; }
  // True when every entry in [lo, hi] has non-zero opacity (then no sub-interval is transparent).
  bool allVisible(int lo, int hi) const { return lo <= hi && visible_[hi + 1] - visible_[lo] == std::uint32_t(hi - lo + 1); }

  // visible_[i]: how many entries below i have non-zero opacity (size() + 1 values), for gathers.
  const std::uint32_t* visibleCounts() const { return visible_.data(); }

  bool usesGradientOpacity() const { return !gradient_.empty(); }
  const float* gradientOpacity() const { return gradient_.data(); }
  int gradientOpacitySize() const { return int(gradient_.size()); }
  float gradientOpacityScale() const { return gradientScale_; }  // entries per gradient unit

 private:
  volume::ValueBins bins_;
  std::vector<TableEntry> entries_;
  std::vector<float> raw_;
  std::vector<std::uint32_t> visible_;  // visible_[i] = entries below i with non-zero opacity
  std::vector<float> gradient_;
  float gradientScale_ = 0.0f;
  double stepOverUnit_ = -1.0;
};

}  // namespace tessera::transfer
