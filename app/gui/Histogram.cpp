// SPDX-License-Identifier: MIT
#include "app/gui/Histogram.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <glm/glm.hpp>

namespace tessera::gui {
namespace {

// Integer voxels: one counter per value of the type (at most 65536), four tables interleaved by voxel
// so that long runs of one value (air) do not wait on one counter's previous increment. Counting over
// the whole type range does not trust the volume's stored range to be current.
template <typename T>
Histogram countIntegers(const T* data, std::size_t count, std::size_t stride, int bins, double minV,
                        double maxV) {
  constexpr long long typeLo = std::numeric_limits<T>::min(), typeHi = std::numeric_limits<T>::max();
  constexpr std::size_t values = std::size_t(typeHi - typeLo + 1);
  std::vector<std::uint32_t> tables(values * 4, 0);
  std::vector<std::uint64_t> perValue(values, 0);
  // uint32 counters: flush well before 2^32 increments can reach one of them.
  constexpr std::size_t kChunk = std::size_t(1) << 31;
  std::uint32_t* t0 = tables.data();
  std::uint32_t* t1 = t0 + values;
  std::uint32_t* t2 = t1 + values;
  std::uint32_t* t3 = t2 + values;
  for (std::size_t start = 0; start < count; start += kChunk * stride) {
    const std::size_t end = std::min(count, start + kChunk * stride);
    std::size_t i = start;
    for (; i + 3 * stride < end; i += 4 * stride) {
      ++t0[std::size_t(data[i] - typeLo)];
      ++t1[std::size_t(data[i + stride] - typeLo)];
      ++t2[std::size_t(data[i + 2 * stride] - typeLo)];
      ++t3[std::size_t(data[i + 3 * stride] - typeLo)];
    }
    for (; i < end; i += stride) ++t0[std::size_t(data[i] - typeLo)];
    for (std::size_t v = 0; v < values; ++v) {
      perValue[v] += std::uint64_t(t0[v]) + t1[v] + t2[v] + t3[v];
      t0[v] = t1[v] = t2[v] = t3[v] = 0;
    }
  }
  // The bins span the values present (and the volume's range, which subsampling may have missed).
  std::size_t first = values, last = 0;
  for (std::size_t v = 0; v < values; ++v)
    if (perValue[v]) first = std::min(first, v), last = v;
  if (first > last) return {};
  first = std::min<std::size_t>(
      first, std::size_t(std::clamp<long long>(std::llround(minV), typeLo, typeHi) - typeLo));
  last = std::max<std::size_t>(
      last, std::size_t(std::clamp<long long>(std::llround(maxV), typeLo, typeHi) - typeLo));
  const std::size_t present = last - first + 1;
  // Whole values per bin, so that every bin holds the same number of distinct values.
  const std::size_t width = std::max<std::size_t>(1, (present + std::size_t(bins) - 1) / std::size_t(bins));
  const std::size_t n = (present + width - 1) / width;
  Histogram h;
  h.minValue = double(typeLo + (long long)first);
  h.maxValue = double(typeLo + (long long)last);
  h.low = h.minValue - 0.5;
  h.high = h.low + double(n * width);
  h.counts.assign(n, 0);
  for (std::size_t v = first; v <= last; ++v) h.counts[(v - first) / width] += perValue[v];
  for (std::uint64_t c : h.counts) h.total += c;
  return h;
}

Histogram countFloats(const float* data, std::size_t count, std::size_t stride, int bins, double minV,
                      double maxV) {
  Histogram h;
  h.low = h.minValue = minV;
  h.high = maxV > minV ? maxV : minV + 1.0;
  h.maxValue = maxV;
  h.counts.assign(std::size_t(bins), 0);
  const double scale = bins / (h.high - h.low);
  for (std::size_t i = 0; i < count; i += stride) {
    const float v = data[i];
    if (!std::isfinite(v)) continue;
    const int b = std::clamp(int((double(v) - h.low) * scale), 0, bins - 1);
    ++h.counts[std::size_t(b)];
    ++h.total;
  }
  return h;
}

}  // namespace

int Histogram::binOf(double v) const {
  if (counts.empty()) return -1;
  const double w = binWidth();
  const double b = w > 0.0 ? std::floor((v - low) / w) : 0.0;
  return int(std::clamp(b, 0.0, double(counts.size() - 1)));
}

std::uint64_t Histogram::countAt(double v) const {
  const int b = binOf(v);
  return b < 0 ? 0 : counts[std::size_t(b)];
}

std::uint64_t Histogram::maxCount() const {
  return counts.empty() ? 0 : *std::max_element(counts.begin(), counts.end());
}

std::uint64_t Histogram::displayPeak() const {
  // A spike is a bin more than three times as tall as both neighbours: a single value (padding, a
  // constant background) rather than a tissue, which spreads over several bins.
  std::uint64_t peak = 0;
  const std::size_t n = counts.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t left = i > 0 ? counts[i - 1] : 0, right = i + 1 < n ? counts[i + 1] : 0;
    if (n >= 8 && counts[i] > 3 * std::max(left, right)) continue;
    peak = std::max(peak, counts[i]);
  }
  return peak > 0 ? peak : maxCount();
}

Histogram Histogram::ofValues(const volume::Volume& vol, int bins, std::size_t maxSamples) {
  const std::size_t count = vol.voxelCount();
  if (count == 0 || bins < 1) return {};
  const std::size_t stride =
      std::max<std::size_t>(1, (count + maxSamples - 1) / std::max<std::size_t>(1, maxSamples));
  Histogram h = volume::dispatchVoxelType(vol.type(), [&](auto zero) {
    using T = decltype(zero);
    if constexpr (std::is_floating_point_v<T>)
      return countFloats(vol.data<float>(), count, stride, bins, vol.minValue(), vol.maxValue());
    else
      return countIntegers(vol.data<T>(), count, stride, bins, vol.minValue(), vol.maxValue());
  });
  h.stride = stride;
  return h;
}

Histogram Histogram::ofGradientMagnitude(const volume::Volume& vol, int bins, std::size_t maxSamples) {
  const glm::ivec3 d = vol.dims();
  if (bins < 1 || d.x < 3 || d.y < 3 || d.z < 3) return {};
  // A lattice step s per axis with about maxSamples points inside the border.
  const double interior = double(d.x - 2) * double(d.y - 2) * double(d.z - 2);
  const int s =
      std::max(1, int(std::ceil(std::cbrt(interior / double(std::max<std::size_t>(1, maxSamples))))));
  // Central differences in index space are mapped to world space by the inverse transpose of the
  // index-to-world matrix (the chain rule).
  const glm::dmat3 toWorld = glm::transpose(glm::inverse(vol.geometry().indexToWorldMatrix()));
  std::vector<float> mags;
  mags.reserve(std::size_t((d.x - 2 + s - 1) / s) * std::size_t((d.y - 2 + s - 1) / s) *
               std::size_t((d.z - 2 + s - 1) / s));
  volume::dispatchVoxelType(vol.type(), [&](auto zero) {
    using T = decltype(zero);
    const T* p = vol.data<T>();
    const std::size_t sx = 1, sy = std::size_t(d.x), sz = std::size_t(d.x) * std::size_t(d.y);
    for (int k = 1; k < d.z - 1; k += s)
      for (int j = 1; j < d.y - 1; j += s)
        for (int i = 1; i < d.x - 1; i += s) {
          const std::size_t c = vol.linearIndex(i, j, k);
          const glm::dvec3 g(0.5 * (double(p[c + sx]) - double(p[c - sx])),
                             0.5 * (double(p[c + sy]) - double(p[c - sy])),
                             0.5 * (double(p[c + sz]) - double(p[c - sz])));
          const double m = glm::length(toWorld * g);
          if (std::isfinite(m)) mags.push_back(float(m));
        }
  });
  if (mags.empty()) return {};
  std::vector<float> sorted = mags;
  const std::size_t q = std::min(sorted.size() - 1, std::size_t(double(sorted.size()) * 0.999));
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(q), sorted.end());
  Histogram h;
  h.low = 0.0;
  h.high = sorted[q] > 0.0f ? double(sorted[q]) : 1.0;
  h.minValue = *std::min_element(mags.begin(), mags.end());
  h.maxValue = *std::max_element(mags.begin(), mags.end());
  h.counts.assign(std::size_t(bins), 0);
  const double scale = bins / h.high;
  for (float m : mags) ++h.counts[std::size_t(std::min(bins - 1, int(double(m) * scale)))];
  h.total = mags.size();
  return h;
}

}  // namespace tessera::gui
