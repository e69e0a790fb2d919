// SPDX-License-Identifier: MIT
#include "core/volume/BrickedVolume.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>

#include "core/volume/ScalarSanitizing.h"
#include "core/util/Check.h"
#include "core/util/Error.h"
#include "core/util/ThreadPool.h"

namespace tessera::volume {
namespace {

template <typename T>
T sanitized(T v, double lo, double hi) {
  if constexpr (std::is_floating_point_v<T>) return T(sanitizeScalar(v, lo, hi));
  return v;
}

// Min / max over windows of L + 1 samples with stride L along rows (L fixed so the window unrolls).
template <typename T, int L>
void reduceX(const T* in, std::size_t rows, int rowLength, int windows, T* lo, T* hi) {
  for (std::size_t row = 0; row < rows; ++row) {
    const T* e = in + row * rowLength;
    for (int x = 0; x < windows; ++x) {
      const T* w = e + x * L;
      T mn = w[0], mx = w[0];
      for (int t = 1; t <= L; ++t) {
        mn = std::min(mn, w[t]);
        mx = std::max(mx, w[t]);
      }
      lo[row * windows + x] = mn;
      hi[row * windows + x] = mx;
    }
  }
}

// Per-worker scratch: the brick plus the layer shared with the next brick, and the leaf reductions.
template <typename T>
struct BrickScratch {
  std::vector<T> ext;           // (B+1)^3 samples, source index clamped (replicated edges)
  std::vector<T> lo[3], hi[3];  // separable min / max after reducing x, then y, then z
};

template <typename T>
void brickOne(const Volume& src, const BrickLayout& layout, const ValueBins& bins, MinMaxOctree& octree,
              std::size_t brick, T* dst, float& brickMin, float& brickMax, BrickScratch<T>& S) {
  const glm::ivec3 d = src.dims();
  const int B = layout.brickSize(), E = B + 1;
  const glm::ivec3 b0 = layout.brickCoord(brick) * B;
  const T* s = src.data<T>();
  const double vlo = src.minValue(), vhi = src.maxValue();
  // Gather the extended brick once from the source; rows inside the volume are plain copies.
  S.ext.resize(std::size_t(E) * E * E);
  for (int z = 0; z < E; ++z) {
    const int k = std::min(b0.z + z, d.z - 1);
    for (int y = 0; y < E; ++y) {
      const int j = std::min(b0.y + y, d.y - 1);
      const T* row = s + src.linearIndex(0, j, k);
      T* e = S.ext.data() + std::size_t(E) * (y + std::size_t(E) * z);
      const int inside = std::clamp(d.x - b0.x, 0, E);
      std::copy(row + b0.x, row + b0.x + inside, e);
      std::fill(e + inside, e + E, row[d.x - 1]);
      if constexpr (std::is_floating_point_v<T>)
        for (int x = 0; x < E; ++x) e[x] = sanitized(e[x], vlo, vhi);
    }
  }
  T* out = dst + brick * layout.brickVoxels();
  for (int z = 0; z < B; ++z)
    for (int y = 0; y < B; ++y) {
      const T* e = S.ext.data() + std::size_t(E) * (y + std::size_t(E) * z);
      std::copy(e, e + B, out + std::size_t(B) * (y + std::size_t(B) * z));
    }
  // Leaves: min / max over each leaf's (leaf + 1)^3 corner samples, reduced one axis at a time. Edge
  // replication means windows reaching past the volume see no new values; leaves whose first cell is
  // past the last sampled cell (base clamp) are empty.
  const int leaf = octree.leafCells(), level = octree.levels() - 1, n = 1 << level;
  // x: each row of E samples becomes n windows of leaf + 1 samples; y and z: windows of leaf + 1 rows
  // (planes) reduced element-wise over contiguous memory.
  S.lo[0].resize(std::size_t(n) * E * E);
  S.hi[0].resize(S.lo[0].size());
  switch (leaf) {
    case 8: reduceX<T, 8>(S.ext.data(), std::size_t(E) * E, E, n, S.lo[0].data(), S.hi[0].data()); break;
    case 4: reduceX<T, 4>(S.ext.data(), std::size_t(E) * E, E, n, S.lo[0].data(), S.hi[0].data()); break;
    case 2: reduceX<T, 2>(S.ext.data(), std::size_t(E) * E, E, n, S.lo[0].data(), S.hi[0].data()); break;
    default: TESSERA_CHECK(false && "octree leaves are 2, 4 or 8 cells");
  }
  // Reduces `planes` planes of `width` values, windows of leaf + 1 planes with stride leaf, per chunk.
  auto reduceRows = [&](const std::vector<T>& inLo, const std::vector<T>& inHi, std::vector<T>& oLo,
                        std::vector<T>& oHi, int chunks, int planes, int width) {
    oLo.resize(std::size_t(chunks) * n * width);
    oHi.resize(oLo.size());
    for (int c = 0; c < chunks; ++c)
      for (int y = 0; y < n; ++y) {
        T* ol = oLo.data() + (std::size_t(c) * n + y) * width;
        T* oh = oHi.data() + (std::size_t(c) * n + y) * width;
        const std::size_t first = (std::size_t(c) * planes + std::size_t(y) * leaf) * width;
        std::copy(inLo.begin() + first, inLo.begin() + first + width, ol);
        std::copy(inHi.begin() + first, inHi.begin() + first + width, oh);
        for (int t = 1; t <= leaf; ++t) {
          const T* il = inLo.data() + first + std::size_t(t) * width;
          const T* ih = inHi.data() + first + std::size_t(t) * width;
          for (int x = 0; x < width; ++x) {
            ol[x] = std::min(ol[x], il[x]);
            oh[x] = std::max(oh[x], ih[x]);
          }
        }
      }
  };
  reduceRows(S.lo[0], S.hi[0], S.lo[1], S.hi[1], E, E, n);  // y: per z plane, rows of n
  reduceRows(S.lo[1], S.hi[1], S.lo[2], S.hi[2], 1, E, n * n);  // z: planes of n x n
  const glm::ivec3 cellMax = glm::max(d - 2, glm::ivec3(0));
  brickMin = std::numeric_limits<float>::infinity();
  brickMax = -brickMin;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const glm::ivec3 c0 = b0 + glm::ivec3(x, y, z) * leaf;
        BinRange r{0xFFFF, 0};
        if (c0.x <= cellMax.x && c0.y <= cellMax.y && c0.z <= cellMax.z) {
          const std::size_t i = std::size_t(x) + std::size_t(n) * (y + std::size_t(n) * z);
          const float mn = float(S.lo[2][i]), mx = float(S.hi[2][i]);
          r = {bins.lowBin(mn), bins.highBin(mx)};
          brickMin = std::min(brickMin, mn);
          brickMax = std::max(brickMax, mx);
        }
        octree.node(brick, octree.nodeIndex(level, x, y, z)) = r;
      }
  octree.buildInnerLevels(brick);
}

std::atomic<std::uint64_t> builds{0};

}  // namespace

std::uint64_t BrickedVolume::buildCount() {
  return builds.load();
}

BrickedVolume::BrickedVolume(const Volume& src, int brickSize, util::ThreadPool& pool, const util::Progress& progress)
    : layout_(src.dims(), brickSize), geometry_(src.geometry()), type_(src.type()) {
  builds.fetch_add(1);
  min_ = src.minValue();
  max_ = src.maxValue();
  bins_ = ValueBins::forRange(type_, min_, max_);
  octree_ = MinMaxOctree(brickSize, layout_.brickCount());
  bytes_ = util::LargeBuffer(layout_.paddedVoxels() * voxelSize(type_));  // every byte is written below
  brickMin_.resize(layout_.brickCount());
  brickMax_.resize(layout_.brickCount());

  // Progress goes out only from worker 0, the thread that called (so observers such as a GUI's
  // progress bar are called on their own thread), at most about 100 times.
  std::atomic<std::size_t> done{0};
  std::atomic<bool> cancelled{false};
  const std::size_t total = layout_.brickCount();
  const std::size_t reportEvery = std::max<std::size_t>(1, total / 100);
  std::size_t reported = 0;
  dispatchVoxelType(type_, [&](auto t) {
    using T = decltype(t);
    T* dst = reinterpret_cast<T*>(bytes_.data());
    std::vector<BrickScratch<T>> scratch(pool.size());
    pool.parallelFor(total, [&](int w, std::size_t brick) {
      if (cancelled.load(std::memory_order_relaxed)) return;
      brickOne<T>(src, layout_, bins_, octree_, brick, dst, brickMin_[brick], brickMax_[brick], scratch[w]);
      const std::size_t n = done.fetch_add(1) + 1;
      if (w == 0 && progress && n >= reported + reportEvery && n < total) {
        reported = n;
        if (!progress(double(n) / double(total))) cancelled = true;
      }
    });
  });
  if (!cancelled && progress && !progress(1.0)) cancelled = true;
  if (cancelled) throw util::Error("<bricking>", "", "cancelled");
}

double BrickedVolume::value(int i, int j, int k) const {
  const std::size_t a = layout_.address(i, j, k);
  return dispatchVoxelType(type_, [&](auto t) { return double(data<decltype(t)>()[a]); });
}

}  // namespace tessera::volume
