// SPDX-License-Identifier: MIT
#pragma once
// tessera::gui::Histogram - how often each scalar value (or gradient magnitude) occurs in a volume, for
// the transfer-function editor's background.
//
// Bins are equally wide and span [low, high). Integer volumes get bins of a whole number of integer
// values (bin i holds the values low + 0.5 + i * width ... + width - 1), so that no bin holds one value
// more than its neighbour and the histogram shows no comb pattern; float volumes get the requested
// number of bins over their finite range. NaN and infinities are never counted.
// Volumes above maxSamples voxels are subsampled: every stride-th voxel in linear order is counted
// (total says how many were). Integer volumes are counted per value first (one table increment per
// voxel, four interleaved tables so repeated values such as air do not serialise on one counter), then
// rebinned: 512 x 512 x 300 int16 takes about 60 ms on one core.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/volume/Volume.h"

namespace tessera::gui {

struct Histogram {
  double low = 0.0, high = 0.0;
  double minValue = 0.0, maxValue = 0.0;  // the smallest and largest value counted (or the volume's range)
  std::vector<std::uint64_t> counts;
  std::uint64_t total = 0;   // values counted: the sum of counts
  std::uint64_t stride = 1;  // value histograms: every stride-th voxel was counted

  bool empty() const { return counts.empty() || total == 0; }
  int size() const { return int(counts.size()); }
  double binWidth() const { return counts.empty() ? 0.0 : (high - low) / double(counts.size()); }
  double binLow(int i) const { return low + i * binWidth(); }
  // The bin holding v, clamped to the first / last bin; -1 when the histogram has no bins.
  int binOf(double v) const;
  std::uint64_t countAt(double v) const;
  // The count that fills the plot height on a linear scale: the tallest bin once the few tallest spikes
  // (air, the scanner's padding value, a constant background) are left out, so that tissue peaks show.
  std::uint64_t displayPeak() const;
  std::uint64_t maxCount() const;

  // The scalar values of `volume` in about `bins` bins over its range (volume.minValue()..maxValue()).
  static Histogram ofValues(const volume::Volume& volume, int bins = 512, std::size_t maxSamples = 64u << 20);
  // World-space gradient magnitudes (central differences, data units per world unit, as the renderer's
  // gradient opacity sees them) at up to maxSamples interior voxels on a regular lattice, in `bins` bins
  // over [0, the 99.9th percentile]; larger magnitudes fall into the last bin.
  static Histogram ofGradientMagnitude(const volume::Volume& volume, int bins = 256,
                                       std::size_t maxSamples = 1u << 20);
};

}  // namespace tessera::gui
