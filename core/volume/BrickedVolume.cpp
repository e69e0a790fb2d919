// SPDX-License-Identifier: MIT
#include "core/volume/BrickedVolume.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>

#include "core/render/RenderContract.h"
#include "core/util/Error.h"
#include "core/util/ThreadPool.h"

namespace tessera::volume {
namespace {

template <typename T>
T sanitized(T v, double lo, double hi) {
  if constexpr (std::is_floating_point_v<T>) return T(render::sanitizeScalar(v, lo, hi));
  return v;
}

template <typename T>
void brickOne(const Volume& src, const BrickLayout& layout, const ValueBins& bins, MinMaxOctree& octree,
              std::size_t brick, T* dst, float& brickMin, float& brickMax) {
  const glm::ivec3 d = src.dims();
  const int B = layout.brickSize();
  const glm::ivec3 b0 = layout.brickCoord(brick) * B;
  const T* s = src.data<T>();
  const double lo = src.minValue(), hi = src.maxValue();
  T* out = dst + brick * layout.brickVoxels();
  // Copy with replicated padding: clamp the source index.
  for (int lz = 0; lz < B; ++lz) {
    const int k = std::min(b0.z + lz, d.z - 1);
    for (int ly = 0; ly < B; ++ly) {
      const int j = std::min(b0.y + ly, d.y - 1);
      const T* row = s + src.linearIndex(0, j, k);
      T* o = out + std::size_t(B) * (ly + std::size_t(B) * lz);
      for (int lx = 0; lx < B; ++lx) o[lx] = sanitized(row[std::min(b0.x + lx, d.x - 1)], lo, hi);
    }
  }
  // Leaves: the sample interval of the cells they cover. Cells with base beyond max(dim-2, 0) are never
  // sampled (RenderContract: cell base clamp), so a leaf made only of such cells is empty.
  const int leaf = octree.leafCells(), level = octree.levels() - 1, n = 1 << level;
  const glm::ivec3 cellMax = glm::max(d - 2, glm::ivec3(0));
  brickMin = std::numeric_limits<float>::infinity();
  brickMax = -brickMin;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const glm::ivec3 c0 = b0 + glm::ivec3(x, y, z) * leaf;
        BinRange r{0xFFFF, 0};
        if (c0.x <= cellMax.x && c0.y <= cellMax.y && c0.z <= cellMax.z) {
          const glm::ivec3 c1 = glm::min(c0 + (leaf - 1), cellMax);
          const glm::ivec3 v1 = glm::min(c1 + 1, d - 1);
          T vmin = std::numeric_limits<T>::max(), vmax = std::numeric_limits<T>::lowest();
          for (int k = c0.z; k <= v1.z; ++k)
            for (int j = c0.y; j <= v1.y; ++j) {
              const T* row = s + src.linearIndex(0, j, k);
              for (int i = c0.x; i <= v1.x; ++i) {
                const T v = sanitized(row[i], lo, hi);
                vmin = std::min(vmin, v);
                vmax = std::max(vmax, v);
              }
            }
          r = {bins.lowBin(float(vmin)), bins.highBin(float(vmax))};
          brickMin = std::min(brickMin, float(vmin));
          brickMax = std::max(brickMax, float(vmax));
        }
        octree.node(brick, octree.nodeIndex(level, x, y, z)) = r;
      }
  octree.buildInnerLevels(brick);
}

}  // namespace

BrickedVolume::BrickedVolume(const Volume& src, int brickSize, util::ThreadPool& pool, const Progress& progress)
    : layout_(src.dims(), brickSize), geometry_(src.geometry()), type_(src.type()) {
  min_ = src.minValue();
  max_ = src.maxValue();
  bins_ = ValueBins::forRange(type_, min_, max_);
  octree_ = MinMaxOctree(brickSize, layout_.brickCount());
  bytes_.resize(layout_.paddedVoxels() * voxelSize(type_));
  brickMin_.resize(layout_.brickCount());
  brickMax_.resize(layout_.brickCount());

  std::atomic<std::size_t> done{0};
  std::atomic<bool> cancelled{false};
  std::mutex progressMutex;
  const std::size_t total = layout_.brickCount();
  const std::size_t reportEvery = std::max<std::size_t>(1, total / 100);
  dispatchVoxelType(type_, [&](auto t) {
    using T = decltype(t);
    T* dst = reinterpret_cast<T*>(bytes_.data());
    pool.parallelFor(total, [&](int, std::size_t brick) {
      if (cancelled.load(std::memory_order_relaxed)) return;
      brickOne<T>(src, layout_, bins_, octree_, brick, dst, brickMin_[brick], brickMax_[brick]);
      const std::size_t n = done.fetch_add(1) + 1;
      if (progress && (n % reportEvery == 0 || n == total)) {
        std::lock_guard lock(progressMutex);
        if (!progress(double(n) / double(total))) cancelled = true;
      }
    });
  });
  if (cancelled) throw util::Error("<bricking>", "", "cancelled");
}

double BrickedVolume::value(int i, int j, int k) const {
  const std::size_t a = layout_.address(i, j, k);
  return dispatchVoxelType(type_, [&](auto t) { return double(data<decltype(t)>()[a]); });
}

}  // namespace tessera::volume
