// SPDX-License-Identifier: MIT
#pragma once
// tessera::volume::BrickedVolume - the renderer's copy of a Volume in bricked layout, with its min-max
// octrees.
//
// Built once per volume (and brick size). Samples keep the source voxel type; non-finite float voxels
// are replaced as RenderContract.h states (sanitizeScalar, ScalarSanitizing.h). Padding samples beyond the volume replicate
// the nearest edge sample. Each brick has a min-max octree over its cells (MinMaxOctree): a node covers
// cells and stores the ValueBins interval of every sample those cells interpolate from - the cells'
// corners, including the layer shared with the next brick - so "the transfer function is zero over the
// node's interval" proves every sample taken inside the node transparent.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/util/LargeBuffer.h"
#include "core/volume/BrickLayout.h"
#include "core/volume/MinMaxOctree.h"
#include "core/volume/ValueBins.h"
#include "core/util/Progress.h"
#include "core/volume/Volume.h"

namespace tessera::util {
class ThreadPool;
}

namespace tessera::volume {

class BrickedVolume {
 public:
  // Progress in [0, 1], called on the thread that builds (never on a worker); returning false cancels
  // (the build then throws util::Error "cancelled").

  BrickedVolume() = default;
  BrickedVolume(const Volume& source, int brickSize, util::ThreadPool& pool, const util::Progress& progress = {});

  // How many bricked volumes this process has built (started), for tests and statistics: whoever
  // renders a volume that is bricked already must not brick it again.
  static std::uint64_t buildCount();

  const BrickLayout& layout() const { return layout_; }
  const Geometry& geometry() const { return geometry_; }
  VoxelType type() const { return type_; }
  const ValueBins& bins() const { return bins_; }
  const MinMaxOctree& octree() const { return octree_; }
  double minValue() const { return min_; }
  double maxValue() const { return max_; }
  // Value range of the samples each brick's cells interpolate from (empty bricks: +inf, -inf).
  const std::vector<float>& brickMin() const { return brickMin_; }
  const std::vector<float>& brickMax() const { return brickMax_; }

  template <typename T>
  const T* data() const {
    return reinterpret_cast<const T*>(bytes_.data());
  }
  std::size_t byteSize() const { return bytes_.size(); }
  // The sample at (i, j, k) through the bricked address (tests).
  double value(int i, int j, int k) const;

 private:
  BrickLayout layout_;
  Geometry geometry_;
  VoxelType type_ = VoxelType::UInt8;
  ValueBins bins_;
  MinMaxOctree octree_;
  double min_ = 0.0, max_ = 0.0;
  std::vector<float> brickMin_, brickMax_;
  util::LargeBuffer bytes_;
};

}  // namespace tessera::volume
