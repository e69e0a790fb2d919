// SPDX-License-Identifier: MIT
#include "core/render/EntryPointBuffer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "core/render/BrickClass.h"
#include "core/util/ThreadPool.h"

namespace tessera::render {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kPad = 0.01;  // voxels

struct Projector {
  const volume::BrickedVolume& vol;
  const transfer::TransferTable& table;
  const RayGenerator& gen;
  glm::dvec3 boxLo, boxHi, maxPos;
  glm::dmat3 toWorld;
  glm::dvec3 origin;
  int k, width, height;

  // Projects the index-space box [lo, hi] (cell extents) into buffer.
  void project(glm::dvec3 lo, glm::dvec3 hi, float* buffer) const {
    lo = glm::max(lo, boxLo) - kPad;
    hi = glm::min(glm::min(hi, maxPos), boxHi) + kPad;
    if (lo.x > hi.x || lo.y > hi.y || lo.z > hi.z) return;
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300, zmin = 1e300;
    bool behind = false;
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 q((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
      const glm::dvec3 s = gen.project(origin + toWorld * q);
      zmin = std::min(zmin, s.z);
      if (!gen.parallel() && s.z <= 1e-9) {
        behind = true;
        continue;
      }
      x0 = std::min(x0, s.x);
      x1 = std::max(x1, s.x);
      y0 = std::min(y0, s.y);
      y1 = std::max(y1, s.y);
    }
    int i0 = 0, i1 = width - 1, j0 = 0, j1 = height - 1;
    if (!behind) {
      i0 = std::max(i0, int(std::ceil((x0 - 1.0) / k - 0.5)));
      i1 = std::min(i1, int(std::floor((x1 + 1.0) / k - 0.5)));
      j0 = std::max(j0, int(std::ceil((y0 - 1.0) / k - 0.5)));
      j1 = std::min(j1, int(std::floor((y1 + 1.0) / k - 0.5)));
    }
    const float t = float(std::max(zmin, 0.0));
    for (int j = j0; j <= j1; ++j) {
      float* row = buffer + std::size_t(j) * width;
      for (int i = i0; i <= i1; ++i) row[i] = std::min(row[i], t);
    }
  }

  bool visible(std::size_t brick, int node) const {
    const volume::BinRange& r = vol.octree().node(brick, node);
    return !table.transparent(r.lo, r.hi);
  }

  std::size_t walk(std::size_t brick, const glm::ivec3& brickOrigin, int level, const glm::ivec3& nodeXYZ,
                   float* buffer) const {
    const volume::MinMaxOctree& oct = vol.octree();
    const int cells = oct.cellsPerNode(level);
    const glm::ivec3 c0 = brickOrigin + nodeXYZ * cells;
    bool allChildren = level + 1 < oct.levels();
    if (allChildren)
      for (int c = 0; c < 8 && allChildren; ++c)
        allChildren = visible(brick, oct.nodeIndex(level + 1, 2 * nodeXYZ.x + (c & 1), 2 * nodeXYZ.y + ((c >> 1) & 1),
                                                   2 * nodeXYZ.z + (c >> 2)));
    if (level + 1 == oct.levels() || allChildren) {
      project(glm::dvec3(c0), glm::dvec3(c0 + cells), buffer);
      return 1;
    }
    std::size_t n = 0;
    for (int c = 0; c < 8; ++c) {
      const glm::ivec3 ch(2 * nodeXYZ.x + (c & 1), 2 * nodeXYZ.y + ((c >> 1) & 1), 2 * nodeXYZ.z + (c >> 2));
      if (visible(brick, oct.nodeIndex(level + 1, ch.x, ch.y, ch.z)))
        n += walk(brick, brickOrigin, level + 1, ch, buffer);
    }
    return n;
  }
};

}  // namespace

void EntryPointBuffer::compute(const volume::BrickedVolume& vol, const volume::Geometry& geo,
                               const transfer::TransferTable& table,
                               const std::vector<std::uint8_t>& brickClass, const glm::dvec3& boxLo,
                               const glm::dvec3& boxHi, const RayGenerator& gen, int k, int width, int height,
                               util::ThreadPool& pool) {
  const std::size_t pixels = std::size_t(width) * height;
  perWorker_.resize(pool.size());
  for (auto& b : perWorker_) b.assign(pixels, kInf);
  const Projector pr{vol, table, gen, boxLo, boxHi, glm::dvec3(geo.dims - 1), geo.indexToWorldMatrix(), geo.origin,
                     k,   width, height};
  std::vector<std::uint32_t> bricks;
  for (std::size_t b = 0; b < brickClass.size(); ++b)
    if (brickClass[b] != kBrickTransparent) bricks.push_back(std::uint32_t(b));
  std::atomic<std::size_t> projected{0};
  pool.parallelFor(bricks.size(), [&](int w, std::size_t i) {
    const std::size_t b = bricks[i];
    const glm::ivec3 origin = vol.layout().brickCoord(b) * vol.layout().brickSize();
    projected += pr.walk(b, origin, 0, glm::ivec3(0), perWorker_[w].data());
  });
  projected_ = projected;
  depth_.assign(pixels, kInf);
  const std::size_t rows = std::size_t(height);
  pool.parallelFor(rows, [&](int, std::size_t j) {
    float* out = depth_.data() + j * width;
    for (const auto& b : perWorker_) {
      const float* in = b.data() + j * width;
      for (int i = 0; i < width; ++i) out[i] = std::min(out[i], in[i]);
    }
  });
}

std::size_t EntryPointBuffer::byteSize() const {
  std::size_t n = depth_.size() * sizeof(float);
  for (const auto& b : perWorker_) n += b.size() * sizeof(float);
  return n;
}

}  // namespace tessera::render
