// SPDX-License-Identifier: MIT
#pragma once
// tessera::volume::Volume - a scalar volume in linear layout (x fastest, then y, then z).
//
// Holds one of the VoxelType scalars with its Geometry. The storage is owned and contiguous; the
// renderer does not read it per frame (it reads the BrickedVolume built from it), loaders write it.
// The scalar range ignores NaN and infinities; hasNonFinite() says whether any were present.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/volume/Geometry.h"
#include "core/volume/VoxelType.h"

namespace tessera::volume {

class Volume {
 public:
  Volume() = default;
  // Allocates dims' voxels of the given type, all zero. Throws util::Error on non-positive dims.
  Volume(VoxelType type, const Geometry& geometry);

  VoxelType type() const { return type_; }
  const Geometry& geometry() const { return geometry_; }
  Geometry& geometry() { return geometry_; }
  const glm::ivec3& dims() const { return geometry_.dims; }
  std::size_t voxelCount() const { return geometry_.voxelCount(); }
  std::size_t byteSize() const { return bytes_.size(); }

  std::byte* bytes() { return bytes_.data(); }
  const std::byte* bytes() const { return bytes_.data(); }
  template <typename T>
  T* data() {
    return reinterpret_cast<T*>(bytes_.data());
  }
  template <typename T>
  const T* data() const {
    return reinterpret_cast<const T*>(bytes_.data());
  }

  std::size_t linearIndex(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(geometry_.dims.x) * (std::size_t(j) + std::size_t(geometry_.dims.y) * std::size_t(k));
  }
  // The voxel as a double (slow path: tests, the reference renderer, loaders).
  double value(int i, int j, int k) const;
  void setValue(int i, int j, int k, double v);

  // Recomputes the finite scalar range; call after writing voxels through data()/bytes().
  void updateRange();
  double minValue() const { return min_; }
  double maxValue() const { return max_; }
  bool hasNonFinite() const { return nonFinite_; }

 private:
  VoxelType type_ = VoxelType::UInt8;
  Geometry geometry_;
  std::vector<std::byte> bytes_;
  double min_ = 0.0, max_ = 0.0;
  bool nonFinite_ = false;
};

}  // namespace tessera::volume
